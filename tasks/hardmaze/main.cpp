// serene_hardmaze: the libfastsim-compatible HardMaze wired to the search algorithms.
#include "tasks/hardmaze/hardmaze_binding.hpp"
#include "experiment/run/task_binary.hpp"

int main(int argc, char** argv) { return serene::run_task_binary(argc, argv, serene::hardmaze_binding()); }
