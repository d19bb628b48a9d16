#include "tasks/antmaze/mujoco_errors.hpp"

#include <mujoco/mujoco.h>

#include <csetjmp>
#include <cstdio>
#include <cstdlib>
#include <mutex>
#include <string>

namespace serene::antmaze {

namespace {

// The handler must not return into MuJoCo. It does not throw either: MuJoCo's
// engine is C, and its own compiler turns these errors into a longjmp out of
// the engine, not into an exception through its frames. So the handler
// jumps back to the call_mujoco() of its thread, across MuJoCo's C frames
// only, and call_mujoco() throws from there.
thread_local std::jmp_buf* error_exit = nullptr;
thread_local char error_message[1024];

[[noreturn]] void on_mujoco_error(const char* message) {
  std::snprintf(error_message, sizeof error_message, "%s", message);
  if (error_exit) std::longjmp(*error_exit, 1);
  // Every engine call goes through call_mujoco(): a bug if not. Still one line, no wait on stdin.
  std::fprintf(stderr, "serene: error: MuJoCo: %s (outside a guarded call)\n", message);
  std::_Exit(1);
}

void ignore_warning(const char*) {}

}  // namespace

void install_mujoco_handlers() {
  static std::once_flag installed;
  std::call_once(installed, [] {
    mju_user_error = on_mujoco_error;
    mju_user_warning = ignore_warning;
  });
}

void call_mujoco(void (*call)(void* context), void* context) {
  std::jmp_buf on_error;
  error_exit = &on_error;
  if (setjmp(on_error) != 0) {
    error_exit = nullptr;
    throw MujocoError(std::string("antmaze: MuJoCo fatal error: ") + error_message);
  }
  call(context);
  error_exit = nullptr;
}

}  // namespace serene::antmaze
