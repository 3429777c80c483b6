#pragma once
// A part file: what one shard of a split job writes (`sh --shard K/N`, `probes --shard K/N`), and
// `probebake merge` joins into the output one process would have written, byte for byte (man
// probebake-merge(1)). NDJSON: a header line
//   {"probebake_part":1,"command":"sh","batch":"<16 hex digits>","shard":K,"shards":N,"items":T}
// (for "probes" also "bake": {...}, what the probe file needs beside the probes), then one line per
// item of the shard, in order. sh: {"index":I,"file":"...","text":"..."}, where text is exactly
// what the one-process run prints for item I. probes: probe I of the bake as BakeProbeShard left it,
//   {"index":I,"valid":b,"relocated":b,"rays":R,"cast":C,"position":X,"requested":X,
//    "backface":D,"noise":D,"sh":S}
// and, when more than half of its back-face hits were on one mesh (BakedProbe::backFaceSource),
//   "backface_source":{"index":I,"mesh":"...","mesh_index":M,"node":"...","node_index":N}
// so that merge can name the meshes that put probes inside geometry without the scene.
// every double as its 64-bit pattern in 16 hex digits (so exact, NaN and Inf included): D one,
// X three (x y z), S the coefficients' (coefficient-major, then RGB).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "probebake/transport/probe_bake.h"
#include "probebake/scene/scene.h"

namespace probebake {

struct PartHeader {
  std::string command;  // the command that wrote it: "sh"
  uint64_t batch = 0;   // Fnv1a64 of the settings and the input list
  int shard = 0, shards = 1;
  uint64_t items = 0;  // items in the whole job, over every shard
  std::string bake;    // "probes": the header's "bake" object as JSON text; empty otherwise
};

struct PartItem {
  uint64_t index = 0;
  std::string file, text;           // "sh"
  std::optional<BakedProbe> probe;  // "probes"
};

struct PartFile {
  std::string path;
  PartHeader header;
  std::vector<PartItem> items;
  // "probes": the names its items give for their backface_source indices (unnamed where none does).
  std::vector<TriangleSource> sources;
};

std::string PartHeaderLine(const PartHeader& header);
// Of either command, by whether it holds a probe; `backFaceSource` names the probe's backFaceSource.
std::string PartItemLine(const PartItem& item, const TriangleSource& backFaceSource = {});

// Reads and checks a part file: the header, and items that belong to its shard, in increasing
// order, below `items`. Errors name the file and the line.
PartFile ReadPartFile(const std::string& path);

}  // namespace probebake
