# The command line's own pieces over CLI11, for every part that has flags (the
# settings' kinds, the harness, serene_campaign, the Python keywords): a whole
# number in a range, one of a setting's names, parsing in the order typed, and
# the one line a binary prints for an error.
add_library(serene_cli STATIC
  command_line.cpp
  error_line.cpp
)
target_link_libraries(serene_cli PUBLIC serene_engine CLI11::CLI11)
serene_install(serene_cli)
