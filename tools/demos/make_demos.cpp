// Writes the bundled demonstration sets: learning_make_demos [DIR] (default data/demos).
#include <exception>
#include <iostream>

#include "tools/demos/bundled_sets.h"

int main(int argc, char** argv) {
  const std::string dir = argc > 1 ? argv[1] : "data/demos";
  try {
    const auto sets = cogil::bundled_demo_sets();
    cogil::write_demo_sets(sets, dir);
    for (const auto& set : sets)
      std::cerr << set.name << ": " << set.demonstrations.size() << " demonstrations\n";
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
