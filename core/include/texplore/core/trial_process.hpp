// Isolated trials: a trial that runs in a child process of its own, so that
// a plugin that crashes, calls exit() or hangs ends only that trial. The
// parent starts its own executable with the hidden command below (with
// posix_spawn: it never forks a multi-threaded process); the child runs
// exactly one trial. It shares two things with the parent:
//
//   descriptor 3, a socket: the request comes in (the run's resolved
//      configuration, the trial, the worker name, the --plugin-path
//      folders), then the report goes out: each finished episode and each
//      plugin warning as they come, then the trial's record as the trial
//      file writer writes it
//   the call board, System V shared memory whose id is in argv: which
//      plugin call each thread of the trial is in and since when, and the
//      trial's stop flag
//
// The parent watches the board (experiment.call_timeout) and the child's
// exit: a signal, an exit without a record or an overrun call fails the
// trial with the cause, named with the call the board shows.
#pragma once

namespace texplore {

// argv[1] of a trial process; not listed by `texplore --help`.
constexpr const char* kTrialProcessCommand = "__trial";

// The child's side: `texplore __trial PARENT_PID BOARD_ID`. Returns only on a usage
// error (exit status 2); otherwise it ends the process itself once its
// record is sent, without running the plugins' exit-time code.
int serve_trial_process(int argc, char** argv);

}  // namespace texplore
