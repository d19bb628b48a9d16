# Each algorithm as the experiment harness sees it (flags, checks, config.json
# part, factory), and the registry that lists them; every .cpp here belongs to it.
file(GLOB binding_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(serene_algorithm_bindings STATIC ${binding_sources})
target_link_libraries(serene_algorithm_bindings PUBLIC serene_algorithms serene_cli CLI11::CLI11 nlohmann_json::nlohmann_json)
serene_install(serene_algorithm_bindings)
