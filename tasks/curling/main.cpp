// serene_curling: the 2-DoF arm pushing a ball, wired to the search algorithms.
#include "tasks/curling/curling_binding.hpp"
#include "experiment/run/task_binary.hpp"

int main(int argc, char** argv) { return serene::run_task_binary(argc, argv, serene::curling_binding()); }
