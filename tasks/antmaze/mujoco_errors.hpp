#pragma once
// MuJoCo's fatal errors as C++ exceptions. Left to itself, MuJoCo reports a
// fatal error (a model whose nstack is too small overflows its stack, say) by
// appending it to MUJOCO_LOG.TXT in the working folder, waiting for Enter on
// stdin and exiting the whole process; a handler that returns lets it go on
// in an undefined state. Every engine call of the task goes through
// call_mujoco(), which turns such an error into a MujocoError on the calling
// thread alone, so that a run fails with one line and a run beside it in
// the same process (serene_campaign) goes on.
#include <stdexcept>

namespace serene::antmaze {

struct MujocoError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Installs MuJoCo's error and warning handlers (process-wide, idempotent).
// Warnings are dropped: the simulator reads them from mjData::warning.
void install_mujoco_handlers();

// Runs `call(context)`, a function of plain C calls into MuJoCo that holds
// no C++ object with a destructor. Throws MujocoError with MuJoCo's message
// if MuJoCo met a fatal error inside it.
void call_mujoco(void (*call)(void* context), void* context);

}  // namespace serene::antmaze
