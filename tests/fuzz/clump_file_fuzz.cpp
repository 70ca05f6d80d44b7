// Fuzzing of the clump-file reader, built with AddressSanitizer and UndefinedBehaviorSanitizer:
// a valid file of five touching elements (with a comment and a blank line) is mutated (bytes
// flipped, replaced, inserted and deleted, the file cut short, a number rewritten huge, tiny,
// not finite or not a number) and read; what reads becomes a clump (connectivity and a coarse
// mass integration). Each input must either give a clump or be refused with invalid_parameter;
// anything else fails the run.
//
//   fuzz_clump_file [inputs] [seed]
#include <pebble/io/clump_file.hpp>

#include <cstdio>
#include <cstdlib>
#include <fuzz/mutate.hpp>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>

namespace {

const std::string valid =
    "# a chain of five elements\n"
    "0 0 0 0.001\n"
    "0.0015 0 0 0.001\n"
    "\n"
    "0.003 0 0 0.0008\n"
    "0.003 0.0012 0 0.0008\n"
    "0.003 0.0012 0.001 0.0005\n";

void clump_edit(std::string& s, std::mt19937_64& rng) {
  static const char* words[] = {"1e308", "-1e308", "4e-320", "nan",  "inf",
                                "-0",    "1e-300", "+5",     "0x10", "1e99999"};
  const std::size_t p = s.find('\n', rng() % (s.size() + 1));
  if (p != std::string::npos && p + 1 < s.size()) s.replace(p + 1, 1, words[rng() % 10]);
}

}  // namespace

int main(int argc, char** argv) {
  const long inputs = argc > 1 ? std::atol(argv[1]) : 20000;
  std::mt19937_64 rng(argc > 2 ? std::strtoull(argv[2], nullptr, 10) : 1);
  return pebble::fuzz::drive(
      "fuzz_clump_file", inputs, [&](long) { return pebble::fuzz::mutate(valid, rng, clump_edit); },
      [](const std::string& input) {
        std::istringstream in(input);
        auto elements = pebble::io::parse_clump_elements(in, "fuzz input", 64);
        const pebble::shape::clump c("fuzz", std::move(elements), 0.05);
        if (!(c.volume() > 0)) throw std::logic_error("a clump without volume was built");
      });
}
