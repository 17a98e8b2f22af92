// png_pixels A.png B.png
//
// Exits 0 when the two PNG files hold the same image: the same header (IHDR) and the
// same image data (IDAT), whatever their other chunks say (POV-Ray writes the time of
// the render, tIME, into each file). The same pixels from the same encoder compress
// to the same bytes, so this compares pixels without decoding them; a difference in
// compression alone would fail it, never pass it.
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <iterator>
#include <string>

#include "checker.hpp"

namespace {

// The IHDR and IDAT chunks of a whole PNG (one that ends with IEND), concatenated.
bool image_chunks(const char* path, std::string& out) {
  std::ifstream in(path, std::ios::binary);
  const std::string data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  static const std::string kSignature("\x89PNG\r\n\x1a\n", 8);
  if (data.compare(0, 8, kSignature) != 0) {
    std::cerr << path << ": not a PNG file\n";
    return false;
  }
  for (std::size_t at = 8; at + 12 <= data.size();) {
    const auto byte = [&](std::size_t i) {
      return static_cast<std::uint32_t>(static_cast<unsigned char>(data[i]));
    };
    const std::uint32_t length =
        byte(at) << 24 | byte(at + 1) << 16 | byte(at + 2) << 8 | byte(at + 3);
    const std::string type = data.substr(at + 4, 4);
    if (at + 12 + length > data.size()) break;
    if (type == "IHDR" || type == "IDAT") out += data.substr(at + 4, 4 + length);
    if (type == "IEND") return true;
    at += 12 + length;
  }
  std::cerr << path << ": not a whole PNG file (no IEND chunk)\n";
  return false;
}

}  // namespace

int main(int argc, char** argv) {
  const keyframe::test::Checker checker{"png_pixels", "A.png B.png"};
  checker.expect_arguments(argc, {2});
  std::string a, b;
  if (!image_chunks(argv[1], a) || !image_chunks(argv[2], b)) return 2;
  if (a != b) {
    std::cout << argv[1] << " and " << argv[2] << " differ in their image data\n";
    return 1;
  }
  return 0;
}
