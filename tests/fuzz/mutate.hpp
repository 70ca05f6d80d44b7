#pragma once
// Mutations for the file-reader fuzzers: a valid input edited 1 to 4 times (a byte replaced or
// a bit flipped, a byte inserted, bytes deleted, the input cut short, a prefix repeated, or a
// format-specific edit of `special`). Each fuzzer checks that every mutant is either read or
// refused with invalid_parameter, under AddressSanitizer and UndefinedBehaviorSanitizer.
#include <pebble/core/error.hpp>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <random>
#include <string>

namespace pebble::fuzz {

/// `special(s, rng)` makes an edit that knows the format (a count or a number rewritten).
template <class Special>
std::string mutate(std::string s, std::mt19937_64& rng, Special&& special) {
  std::uniform_int_distribution<int> byte(0, 255), kind(0, 6);
  const auto at = [&] {
    return std::uniform_int_distribution<std::size_t>(0, s.empty() ? 0 : s.size() - 1)(rng);
  };
  const int edits = 1 + static_cast<int>(rng() % 4);
  for (int e = 0; e < edits; ++e) {
    switch (kind(rng)) {
      case 0:
        if (!s.empty()) s[at()] = static_cast<char>(byte(rng));
        break;
      case 1:
        if (!s.empty()) s[at()] ^= static_cast<char>(1 << (rng() % 8));
        break;
      case 2:
        s.insert(s.begin() + static_cast<std::ptrdiff_t>(s.empty() ? 0 : at()),
                 static_cast<char>(byte(rng)));
        break;
      case 3:
        if (!s.empty()) s.erase(at(), 1 + rng() % 8);
        break;
      case 4:
        s.resize(s.empty() ? 0 : at());
        break;
      case 5:
        special(s, rng);
        break;
      default:
        s += s.substr(0, at());  // repeated content
        break;
    }
  }
  return s;
}

/// Feeds `inputs` inputs, next_input(i) each, to read(input): each must be read (return) or
/// refused with invalid_parameter; anything else is reported and makes the result 1 (the
/// program's exit code).
template <class NextInput, class Read>
int drive(const char* name, long inputs, NextInput&& next_input, Read&& read) {
  long accepted = 0, refused = 0;
  for (long i = 0; i < inputs; ++i) {
    const std::string input = next_input(i);
    try {
      read(input);
      ++accepted;
    } catch (const invalid_parameter&) {
      ++refused;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "%s: input %ld: unexpected %s\n", name, i, e.what());
      return 1;
    }
  }
  std::printf("%s: %ld inputs, %ld read, %ld refused, no other outcome\n", name, inputs, accepted,
              refused);
  return 0;
}

}  // namespace pebble::fuzz
