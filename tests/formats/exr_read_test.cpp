// ReadExr takes some files through OpenEXR's core decoder and the rest through its C++ reader
// (formats/exr_file.cpp): whichever way a file goes, its texels must be the C++ reader's, bit for
// bit. Every compression, half and float, R, G, B with and without A, an odd size of several chunks
// and a data window away from the origin.
#include <gtest/gtest.h>

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfOutputFile.h>
#include <Imath/half.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "probebake/core/error.h"
#include "probebake/formats/exr_file.h"

namespace probebake {
namespace {

void WriteTestExr(const std::string& path, Imf::Compression compression, Imf::PixelType type, bool alpha) {
  const int w = 37, h = 41;
  const Imath::Box2i window({3, -5}, {3 + w - 1, -5 + h - 1});
  Imf::Header header(window, window);
  header.compression() = compression;
  const char* names[4] = {"R", "G", "B", "A"};
  const int channels = alpha ? 4 : 3;
  for (int c = 0; c < channels; ++c) header.channels().insert(names[c], Imf::Channel(type));
  std::vector<float> texels(size_t(w) * h * 4);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < 4; ++c)
        texels[(size_t(y) * w + x) * 4 + c] = float(std::exp(std::sin(0.37 * x + 1.3 * c) * 3.0 + std::cos(0.21 * y)) - 0.5);
  // The C++ writer converts no pixel types: a half file takes a half frame buffer.
  std::vector<Imath::half> halves(texels.begin(), texels.end());
  Imf::OutputFile file(path.c_str(), header);
  Imf::FrameBuffer fb;
  for (int c = 0; c < channels; ++c) {
    if (type == Imf::HALF)
      fb.insert(names[c], Imf::Slice::Make(Imf::HALF, halves.data() + c, window, 4 * sizeof(Imath::half), 4 * sizeof(Imath::half) * size_t(w)));
    else fb.insert(names[c], Imf::Slice::Make(Imf::FLOAT, texels.data() + c, window, 4 * sizeof(float), 4 * sizeof(float) * size_t(w)));
  }
  file.setFrameBuffer(fb);
  file.writePixels(h);
}

std::vector<float> ReadWithTheCppReader(const std::string& path) {
  Imf::InputFile file(path.c_str());
  const Imath::Box2i window = file.header().dataWindow();
  const int w = window.max.x - window.min.x + 1, h = window.max.y - window.min.y + 1;
  std::vector<float> texels(size_t(w) * h * 4);
  Imf::FrameBuffer fb;
  const char* names[4] = {"R", "G", "B", "A"};
  for (int c = 0; c < 4; ++c)
    fb.insert(names[c],
              Imf::Slice::Make(Imf::FLOAT, texels.data() + c, window, 4 * sizeof(float), 4 * sizeof(float) * size_t(w), 1, 1, c == 3 ? 1.0 : 0.0));
  file.setFrameBuffer(fb);
  file.readPixels(window.min.y, window.max.y);
  return texels;
}

TEST(ExrRead, EveryKindOfFileGivesTheCppReadersTexels) {
  const std::string dir = ::testing::TempDir();
  const Imf::Compression compressions[] = {Imf::NO_COMPRESSION,   Imf::RLE_COMPRESSION,   Imf::ZIPS_COMPRESSION, Imf::ZIP_COMPRESSION,
                                           Imf::PIZ_COMPRESSION,  Imf::PXR24_COMPRESSION, Imf::B44_COMPRESSION,  Imf::B44A_COMPRESSION,
                                           Imf::DWAA_COMPRESSION, Imf::DWAB_COMPRESSION};
  for (const Imf::Compression compression : compressions)
    for (const Imf::PixelType type : {Imf::HALF, Imf::FLOAT})
      for (const bool alpha : {false, true}) {
        const std::string path =
            dir + "/exr_read_" + std::to_string(int(compression)) + "_" + std::to_string(int(type)) + (alpha ? "_a" : "") + ".exr";
        WriteTestExr(path, compression, type, alpha);
        const std::vector<float> expected = ReadWithTheCppReader(path);
        const DecodedImage got = ReadExr(path);
        const std::string what =
            path + ": compression " + std::to_string(int(compression)) + ", type " + std::to_string(int(type)) + (alpha ? ", alpha" : "");
        ASSERT_EQ(got.image.Width(), 37) << what;
        ASSERT_EQ(got.image.Height(), 41) << what;
        EXPECT_EQ(got.info.channels, alpha ? 4 : 3) << what;
        EXPECT_EQ(got.info.pixelType, type == Imf::HALF ? "half" : "float") << what;
        EXPECT_EQ(std::memcmp(got.image.Data(), expected.data(), expected.size() * sizeof(float)), 0) << what;
        std::filesystem::remove(path);
      }
}

// ZIP chunks are inflated by libdeflate (formats/exr_file.cpp), not by the core's zlib: a chunk whose
// deflate stream or checksum is damaged must still fail with the file's name and the scanline, not
// decode to garbage. A byte of the last chunk's data (at the file's end) is flipped at three
// places in turn: the deflate stream breaks, or its checksum no longer matches.
TEST(ExrRead, DamagedZipChunkFailsNamingTheFile) {
  const std::string path = ::testing::TempDir() + "/exr_read_damaged_zip.exr";
  {
    // smooth texels, so that every chunk is deflated (the writer stores a chunk that deflate does
    // not shrink as it is, as WriteTestExr's mostly are)
    const int w = 64, h = 48;
    Imf::Header header(w, h);
    header.compression() = Imf::ZIP_COMPRESSION;
    std::vector<float> texels(size_t(w) * h * 4);
    for (size_t t = 0; t < texels.size(); ++t) {
      const size_t row = t / 4 / size_t(w);  // each row one value
      texels[t] = float(row) * 0.25f;
    }
    Imf::FrameBuffer fb;
    const char* names[3] = {"R", "G", "B"};
    for (int c = 0; c < 3; ++c) {
      header.channels().insert(names[c], Imf::Channel(Imf::FLOAT));
      fb.insert(names[c], Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(texels.data() + c), 4 * sizeof(float), 4 * sizeof(float) * size_t(w)));
    }
    Imf::OutputFile file(path.c_str(), header);
    file.setFrameBuffer(fb);
    file.writePixels(h);
  }
  ASSERT_EQ(ReadExr(path).image.Texel(5, 47)[1], 47 * 0.25f);
  std::string bytes;
  {
    std::ifstream in(path, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  for (const size_t back : {size_t(3), size_t(10), size_t(20)}) {
    std::string damaged = bytes;
    damaged[damaged.size() - back] = char(damaged[damaged.size() - back] ^ 0x5a);
    {
      std::ofstream out(path, std::ios::binary | std::ios::trunc);
      out << damaged;
    }
    try {
      ReadExr(path);
      ADD_FAILURE() << "a damaged chunk read without an error (byte " << back << " from the end)";
    } catch (const Error& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("exr_read_damaged_zip.exr"), std::string::npos) << what;
      EXPECT_NE(what.find("scanline"), std::string::npos) << what;
    }
  }
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace probebake
