// demo: the guided demonstration of the whole system on its embedded defaults (a SQLite library,
// the MuJoCo body): told to push the box, the robot must be taught; it learns reaching and pushing
// from the bundled demonstrations (Appendix E's dialogue), plans, rehearses, chooses an arm,
// executes in physics, learns the yo-yo by segmentation, and finally hears a spoken command.
#pragma once

#include <string>

namespace cogil {

// Narrates on stdout and writes its library and files into `dir` (emptied of an old library).
void run_guided_demo(const std::string& dir);

}  // namespace cogil
