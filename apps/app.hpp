#pragma once
#include <string>
#include <vector>

namespace tsuchi::app {
// `tsuchi bench`'s options (its --help lists them).
struct BenchArguments {
  long particles = 140000, steps = 100, repeat = 3;
  std::vector<int> threads{1, 2};
  std::string shape = "linear", law = "linear_elastic";
  bool laws = false, checkpoint = false;
};
// `tsuchi bench`: particle-steps per second of a 2-D block on each thread count asked for.
int bench(const BenchArguments& arguments);
}  // namespace tsuchi::app
