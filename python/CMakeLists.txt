# The Python module serene (docs/python.md): the extension serene._core over
# the task and algorithm bindings, and the package's Python files beside it in
# build/python/serene, so that PYTHONPATH=build/python imports it.
pybind11_add_module(serene_python_core
  src/ask_tell_run.cpp
  src/array_seam.cpp
  src/keyword_settings.cpp
  src/kept_run.cpp
  src/settings_reference.cpp
  src/module.cpp
)
set_target_properties(serene_python_core PROPERTIES
  OUTPUT_NAME _core
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/serene)
target_link_libraries(serene_python_core PRIVATE serene_task_registry)
if(mujoco_FOUND)
  target_compile_definitions(serene_python_core PRIVATE SERENE_WITH_ANTMAZE)
endif()

# The module is a shared library: the project's static libraries it links are
# built position-independent (the task binaries link the same objects; their
# results are unchanged, run files compared). Executables keep their flags.
function(serene_position_independent target)
  get_target_property(type ${target} TYPE)
  get_target_property(imported ${target} IMPORTED)
  get_target_property(done ${target} POSITION_INDEPENDENT_CODE)
  if(imported OR done OR NOT type STREQUAL "STATIC_LIBRARY")
    return()
  endif()
  set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  get_target_property(links ${target} LINK_LIBRARIES)
  foreach(link IN LISTS links)
    if(TARGET ${link})
      serene_position_independent(${link})
    endif()
  endforeach()
endfunction()
serene_position_independent(serene_task_registry)

# The package's files and its assets (links to the shipped maze and ant models in
# the source tree, copied as files: serene/_assets.py).
file(GLOB package_files LIST_DIRECTORIES false CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/serene/*
     ${CMAKE_CURRENT_SOURCE_DIR}/serene/assets/*)
set(copied_package_files)
foreach(source IN LISTS package_files)
  file(RELATIVE_PATH file_name "${CMAKE_CURRENT_SOURCE_DIR}/serene" "${source}")
  set(copy "${CMAKE_CURRENT_BINARY_DIR}/serene/${file_name}")
  add_custom_command(OUTPUT "${copy}" COMMAND ${CMAKE_COMMAND} -E copy_if_different "${source}" "${copy}"
                     DEPENDS "${source}")
  list(APPEND copied_package_files "${copy}")
endforeach()
add_custom_target(serene_python_package ALL DEPENDS ${copied_package_files})
add_dependencies(serene_python_core serene_python_package)

if(SERENE_BUILD_TESTS)
  # pytest compares against the CLI binaries of this build tree, which it finds
  # through SERENE_BUILD_DIR; the examples run with a small budget.
  set(python_environment "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR}" "SERENE_BUILD_DIR=${PROJECT_BINARY_DIR}"
                         "PYTHONDONTWRITEBYTECODE=1")
  set(pytest_sanitizer_options)
  if(SERENE_SANITIZE)
    # Under the sanitizer job (scripts/test-sanitize.sh) the interpreter is not
    # instrumented: AddressSanitizer's runtime must be loaded before the
    # module, and the C++ runtime with it, whose __cxa_throw it intercepts.
    # CPython does not free all it allocates before it exits, so leaks are not
    # looked for in these processes; the gtest suite runs the same C++ code
    # with leak checks. pytest captures only Python's streams, so that a
    # report on stderr reaches the test's output though the process aborts.
    # The GIL test's batch of 20 000 arm genomes takes 40 s there; the other
    # tests evaluate through the same code.
    foreach(runtime libasan.so libstdc++.so)
      execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=${runtime} OUTPUT_VARIABLE path
                      OUTPUT_STRIP_TRAILING_WHITESPACE)
      list(APPEND preloaded "${path}")
    endforeach()
    list(JOIN preloaded ":" preloaded)
    list(APPEND python_environment "LD_PRELOAD=${preloaded}")
    set(pytest_sanitizer_options --capture=sys -k "not test_simulation_releases_the_gil")
  endif()
  add_test(NAME python.pytest
           COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${pytest_sanitizer_options} ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(python.pytest PROPERTIES ENVIRONMENT "${python_environment}")
  set(python_tests python.pytest)
  # pip install . into a fresh venv, building in this tree (scripts/test-pip-install.sh);
  # not in the sanitizer job, whose module the venv's interpreter could not load.
  add_test(NAME python.pip_install COMMAND ${PROJECT_SOURCE_DIR}/scripts/test-pip-install.sh ${PROJECT_BINARY_DIR})
  set_tests_properties(python.pip_install PROPERTIES ENVIRONMENT "PYTHON=${Python_EXECUTABLE}")
  file(GLOB examples CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/examples/*.py)
  foreach(example IN LISTS examples)
    get_filename_component(example_name "${example}" NAME_WE)
    add_test(NAME python.example.${example_name} COMMAND ${Python_EXECUTABLE} ${example})
    set_tests_properties(python.example.${example_name} PROPERTIES
                         ENVIRONMENT "${python_environment};SERENE_EXAMPLE_BUDGET=2000")
    list(APPEND python_tests python.example.${example_name})
  endforeach()
  if(SERENE_SANITIZE)
    set_tests_properties(${python_tests} PROPERTIES LABELS sanitize
                         ENVIRONMENT_MODIFICATION "ASAN_OPTIONS=string_append::detect_leaks=0")
  endif()
endif()
