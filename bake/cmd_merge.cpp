// probebake merge PART...: joins the part files of a split job (`--shard K/N`) into the output one
// process would have written, byte for byte, after checking that the parts are one batch's, that
// none is missing, repeated or cut short.
#include <cerrno>
#include <cstring>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>

#include "bake/command.h"
#include "bake/forward.h"
#include "bake/text_output.h"
#include "probebake/core/error.h"
#include "probebake/formats/atomic_file.h"
#include "probebake/formats/part_file.h"
#ifndef PROBEBAKE_FORWARD_BAKE
#include "bake/jobs/probe_job.h"
#endif

namespace probebake::cli {
namespace {

struct MergeFlags {
  std::vector<std::string> parts;
  std::string output;
  bool missing = false;
};

std::string BatchText(const PartHeader& h) {
  char batch[17];
  std::snprintf(batch, sizeof batch, "%016llx", static_cast<unsigned long long>(h.batch));
  return std::string("'") + h.command + "' batch " + batch + " of " + std::to_string(h.shards) + " shards and " + std::to_string(h.items) + " items";
}

std::string ListOf(const std::vector<int>& shards) {
  std::string text;
  for (size_t k = 0; k < shards.size() && k < 20; ++k) text += (k ? ", " : "") + std::to_string(shards[k]);
  if (shards.size() > 20) text += ", ... (" + std::to_string(shards.size()) + " in all)";
  return text;
}

int RunMerge(const MergeFlags& f) {
  for (const std::string& p : f.parts) ProtectInput(p);
  std::vector<PartFile> parts;
  parts.reserve(f.parts.size());
  std::map<int, size_t> byShard;  // shard -> its part
  for (const std::string& path : f.parts) {
    parts.push_back(ReadPartFile(path));
#ifdef PROBEBAKE_FORWARD_BAKE
    // Probe parts are merged by probebake-bake, which links the baker's code (bake/forward.h).
    if (parts.front().header.command == "probes" && !f.missing) return RunInBaker();
#endif
    const PartFile& part = parts.back();
    const PartHeader &h = part.header, &first = parts.front().header;
    if (h.command != first.command || h.batch != first.batch || h.shards != first.shards || h.items != first.items)
      throw Error("'" + path + "' belongs to another batch: " + BatchText(h) + ", not " + BatchText(first) + " as '" + parts.front().path + "'");
    const auto [at, added] = byShard.emplace(h.shard, parts.size() - 1);
    if (!added)
      throw Error("'" + path + "' and '" + parts[at->second].path + "' are both shard " + std::to_string(h.shard) + " of " +
                  std::to_string(h.shards));
  }
  const PartHeader& batch = parts.front().header;
  std::vector<int> absent;
  for (int k = 0; k < batch.shards; ++k)
    if (!byShard.count(k)) absent.push_back(k);
  if (f.missing) {
    for (int k : absent) std::cout << k << "\n";
    return 0;
  }
  if (!absent.empty())
    throw Error("shard" + std::string(absent.size() > 1 ? "s " : " ") + ListOf(absent) + " of " + std::to_string(batch.shards) + " missing (run " +
                (absent.size() > 1 ? "them" : "it") + "; 'probebake merge --missing PARTS' lists them)");
  for (const PartFile& part : parts) {
    const uint64_t k = uint64_t(part.header.shard), n = uint64_t(part.header.shards);
    const uint64_t expected = batch.items > k ? (batch.items - k + n - 1) / n : 0;
    if (part.items.size() == expected) continue;
    uint64_t lacking = k;
    for (const PartItem& item : part.items)
      if (item.index == lacking) lacking += n;
      else break;
    throw Error("'" + part.path + "' lacks item " + std::to_string(lacking) + " of shard " + std::to_string(k) + " (" +
                std::to_string(part.items.size()) + " of " + std::to_string(expected) +
                " present: an input failed or the run was cut short); rerun shard " + std::to_string(k) + "/" + std::to_string(n));
  }

  if (batch.command == "probes") {
#ifdef PROBEBAKE_FORWARD_BAKE
    throw Error("probe parts are merged by probebake-bake");  // not reached: forwarded above
#else
    if (f.output.empty()) throw UsageError("merge of probe parts: give the probe file to write, -o NAME.json");
    std::vector<const PartFile*> shards;
    shards.reserve(size_t(batch.shards));
    for (int k = 0; k < batch.shards; ++k) shards.push_back(&parts[byShard.at(k)]);
    const ProbeJobReport r = MergeProbeParts(shards, f.output);
    for (const std::string& w : r.warnings) std::cerr << "probebake merge: warning: " << w << "\n";
    if (r.invalid)
      std::cerr << "probebake merge: warning: " << r.invalid << " of " << r.probes
                << " probes are inside geometry and were filled from their neighbours\n";
    if (r.missedNoiseTarget)
      std::cerr << "probebake merge: warning: " << r.missedNoiseTarget << " of " << r.probes
                << " probes missed the noise target at the most rays (worst noise " << r.worstNoise << "); raise --max-rays\n";
    return 0;
#endif
  }
  TextOutput output(f.output);
  const uint64_t n = uint64_t(batch.shards);
  for (uint64_t i = 0; i < batch.items; ++i) output.Stream() << parts[byShard.at(int(i % n))].items[i / n].text;
  output.Commit();
  return 0;
}

}  // namespace

Command RegisterMerge(CLI::App& app) {
  auto flags = std::make_shared<MergeFlags>();
  CLI::App* sub = app.add_subcommand("merge", "Join the part files of a job split with --shard into its one-process output");
  sub->add_option("part", flags->parts, "Part files, one per shard, in any order")->required();
  sub->add_option("-o,--output", flags->output, "Write the merged output to this file instead of stdout (probe parts: the probe file NAME.json)");
  sub->add_flag("--missing", flags->missing, "Only list the shards not among PARTS, one number per line");
  return {sub, [flags] { return RunMerge(*flags); }};
}

}  // namespace probebake::cli
