#pragma once
#include <string>
#include <vector>

namespace tsuchi::app {
// `tsuchi bench`: particle-steps per second of a 2-D linear-elastic problem on 1 and 2 threads.
int bench(const std::vector<std::string>& args);
}  // namespace tsuchi::app
