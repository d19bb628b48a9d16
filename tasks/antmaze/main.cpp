// serene_antmaze: the MuJoCo ant maze wired to the search algorithms.
#include "tasks/antmaze/antmaze_binding.hpp"
#include "experiment/run/task_binary.hpp"

int main(int argc, char** argv) { return serene::run_task_binary(argc, argv, serene::antmaze_binding()); }
