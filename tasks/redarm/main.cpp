// serene_redarm: the 20-DoF redundant arm wired to the search algorithms.
#include "tasks/redarm/redarm_binding.hpp"
#include "experiment/run/task_binary.hpp"

int main(int argc, char** argv) { return serene::run_task_binary(argc, argv, serene::redarm_binding()); }
