// Fuzzing of the STL reader, built with AddressSanitizer and UndefinedBehaviorSanitizer: valid
// ASCII and binary files of a few triangles are mutated (bytes flipped, replaced, inserted and
// deleted, the file cut short, a triangle count or a number rewritten) and parsed. Each input
// must either give triangles or be refused with invalid_parameter; anything else (another
// exception, a sanitizer report, a crash) fails the run.
//
//   fuzz_stl_reader [inputs] [seed]
#include <pebble/io/stl_reader.hpp>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fuzz/mutate.hpp>
#include <random>
#include <string>
#include <vector>

namespace {

std::string ascii_file() {
  return "solid fuzz\n"
         " facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n   vertex 1 0 0\n   vertex 0 1 0\n"
         "  endloop\n endfacet\n"
         " facet normal 0 0 1\n  outer loop\n   vertex 1 0 0\n   vertex 1 1 0\n   vertex 0 1 0\n"
         "  endloop\n endfacet\nendsolid fuzz\n";
}

std::string binary_file() {
  std::string out(80, 'x');
  const std::uint32_t count = 2;
  out.append(reinterpret_cast<const char*>(&count), 4);
  const float triangles[2][12] = {{0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0},
                                  {0, 0, 1, 1, 0, 0, 1, 1, 0, 0, 1, 0}};
  for (const auto& t : triangles) {
    out.append(reinterpret_cast<const char*>(t), sizeof t);
    out.append(2, '\0');
  }
  return out;
}

/// The STL-specific edits: a binary count that disagrees (or agrees with a cut file), or a
/// number rewritten huge, tiny, not finite or not a number.
void stl_edit(std::string& s, std::mt19937_64& rng) {
  if (rng() % 2 && s.size() >= 84) {
    const auto count = static_cast<std::uint32_t>(rng() % 2 ? rng() : (s.size() - 84) / 50);
    std::memcpy(s.data() + 80, &count, 4);
    return;
  }
  static const char* words[] = {"1e308", "-1e308", "1e-320", "nan",
                                "inf",   "0x1p3",  "--1",    "1e99999"};
  const std::size_t p = s.find("vertex");
  if (p != std::string::npos && p + 7 < s.size()) s.replace(p + 7, 1, words[rng() % 8]);
}

}  // namespace

int main(int argc, char** argv) {
  const long inputs = argc > 1 ? std::atol(argv[1]) : 20000;
  std::mt19937_64 rng(argc > 2 ? std::strtoull(argv[2], nullptr, 10) : 1);
  const std::vector<std::string> seeds{ascii_file(), binary_file()};
  return pebble::fuzz::drive(
      "fuzz_stl_reader", inputs,
      [&](long i) { return pebble::fuzz::mutate(seeds[i % 2], rng, stl_edit); },
      [](const std::string& input) {
        const pebble::io::stl_triangles t = pebble::io::parse_stl(input, "fuzz input");
        if (!t.triangles.empty()) pebble::wall::mesh(t.vertices, t.triangles, "fuzz input");
      });
}
