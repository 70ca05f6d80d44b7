#pragma once
// The command line of the examples that run particles for a time:
//   --particles N  --time seconds  --out directory  --checkpoint-minutes M  --resume
// (checkpoints: common/checkpointed_run.hpp), and any options of the example's own. Anything
// else stops the program with exit code 2.
#include <common/checkpointed_run.hpp>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <map>
#include <string>

namespace examples {

struct run_options {
  int particles;  ///< 0: the example has no --particles
  double time;    ///< simulated [s]
  std::filesystem::path out;
  double checkpoint_minutes = 10;  ///< wall-clock time between checkpoints
  bool resume = false;             ///< continue from the newest checkpoint in `out`

  checkpointing checkpoints() const { return {out, checkpoint_minutes, resume}; }
};

/// An example's own options: each takes a value, given to its function.
using own_options = std::map<std::string, std::function<void(const std::string&)>>;
/// An example's own flags: options without a value.
using own_flags = std::map<std::string, std::function<void()>>;

/// The options given on the command line, the others as in `defaults`.
inline run_options parse_run_options(int argc, char** argv, run_options defaults,
                                     const own_options& own = {}, const own_flags& flags = {}) {
  run_options o = defaults;
  for (int i = 1; i < argc; i += 2) {
    const std::string key = argv[i];
    if (key == "--resume") {
      o.resume = true;
      --i;  // a flag: no value follows
      continue;
    }
    if (const auto flag = flags.find(key); flag != flags.end()) {
      flag->second();
      --i;
      continue;
    }
    if (i + 1 == argc) {
      std::fprintf(stderr, "option %s needs a value\n", key.c_str());
      std::exit(2);
    }
    if (key == "--particles" && defaults.particles > 0)
      o.particles = std::atoi(argv[i + 1]);
    else if (key == "--time")
      o.time = std::atof(argv[i + 1]);
    else if (key == "--out")
      o.out = argv[i + 1];
    else if (key == "--checkpoint-minutes")
      o.checkpoint_minutes = std::atof(argv[i + 1]);
    else if (const auto it = own.find(key); it != own.end())
      it->second(argv[i + 1]);
    else {
      std::fprintf(stderr, "unknown option %s\n", key.c_str());
      std::exit(2);
    }
  }
  return o;
}

}  // namespace examples
