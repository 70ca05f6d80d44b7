#pragma once
// PEBBLE_HOT marks the loops that run once per contact or per body each step. It asks the
// compiler to inline everything they call, recursively (GCC and Clang: flatten). Without it a
// compiler weighing a large translation unit may keep the force law, or even an Eigen
// assignment inside it, out of line; a call then forces the contact frame into memory and keeps
// alive the fields a policy never reads. Inlined, they vanish: "zero overhead for what is not
// chosen" rests on this. Measured in docs/benchmarks.md.

#if defined(__GNUC__) || defined(__clang__)
#define PEBBLE_HOT [[gnu::flatten]]
#else
#define PEBBLE_HOT
#endif
