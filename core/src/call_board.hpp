// Internal: which plugin call each thread of a trial is in, and since when,
// for the per-call watchdog (experiment.call_timeout) and for naming the call
// a crashed trial process died in. The board is plain atomics with no
// pointers, so it works the same in this process and in memory shared with
// the child process of an isolated trial (texplore/core/trial_process.hpp).
#pragma once

#include <atomic>
#include <cstdint>
#include <string>
#include <vector>

#include "texplore/core/config.hpp"

namespace texplore::detail {

// The host's calls into plugins that a trial makes, and its own phases that
// run plugin code (loading libraries runs their constructors).
enum class PluginCall : uint32_t {
  none = 0,
  load_plugins,
  create_agent,
  destroy_agent,
  env_seed_experiences,
  env_reset,
  env_step,
  env_realtime_start,
  env_realtime_submit,
  env_realtime_wait,
  env_realtime_stop,
  model_copy,
  model_update,
  planner_plan,
  planner_action_values,
  planner_model_changed,
  planner_observe,
  planner_episode_end,
  explorer_choose,
  explorer_episode_end,
  explorer_observe,
  explorer_act,
  explorer_view_member,
  explorer_strategies,
};

// One slot per thread of a trial that calls plugins, so that RTMBA's
// concurrent activities do not overwrite each other's entries: the act
// thread (and every call of the sequential architecture), the model thread,
// and one per planning chain.
constexpr uint32_t kActSlot = 0;
constexpr uint32_t kModelSlot = 1;
constexpr uint32_t kFirstPlanningSlot = 2;
constexpr uint32_t kCallSlots = kFirstPlanningSlot + 256;  // architecture.planning_threads <= 256

struct CallSlot {
  std::atomic<uint64_t> started_ns;  // steady clock at the call's start; 0: not in a call
  std::atomic<uint64_t> budget_ns;   // time the call is given on top of the timeout (a plan's budget)
  std::atomic<uint32_t> call;        // the call in progress, else the last one made
};

struct CallBoard {
  std::atomic<uint64_t> timeout_ns;  // experiment.call_timeout; 0: no watchdog
  // Where the act thread is (0-based); episode kNowhere before the first reset.
  std::atomic<uint32_t> episode;
  std::atomic<uint32_t> step;
  // An isolated trial's stop flag: its parent (or a signal) sets it, the
  // child's runner reads it as the in-process runner reads the run's flag.
  std::atomic<bool> stop;
  CallSlot slots[kCallSlots];

  static constexpr uint32_t kNowhere = UINT32_MAX;
};
static_assert(std::atomic<uint64_t>::is_always_lock_free && std::atomic<uint32_t>::is_always_lock_free &&
                  std::atomic<bool>::is_always_lock_free,
              "a CallBoard in shared memory needs address-free (lock-free) atomics");

// Sets a board to "nothing yet" (memory from mmap is zero but for `episode`).
void reset_board(CallBoard& board, double call_timeout_seconds);

uint64_t steady_now_ns();

// Marks a call in `slot` of `board` (null: nothing) for its lifetime.
class CallScope {
 public:
  CallScope(CallBoard* board, uint32_t slot, PluginCall call, uint64_t budget_ns = 0);
  ~CallScope();
  CallScope(const CallScope&) = delete;
  CallScope& operator=(const CallScope&) = delete;

 private:
  CallSlot* slot_;
};

// Records where the act thread is, for the messages.
void mark_position(CallBoard* board, uint32_t episode, uint32_t step);

// A call in progress, as read from a board.
struct ActiveCall {
  uint32_t slot = 0;
  PluginCall call = PluginCall::none;
  uint64_t started_ns = 0;
  uint64_t budget_ns = 0;
};
std::vector<ActiveCall> active_calls(const CallBoard& board);
// The first active call that has run longer than the board's timeout plus
// its budget; call == none when there is none (or no timeout).
ActiveCall overdue_call(const CallBoard& board, uint64_t now_ns);

// "env plugin 'two_rooms' step()", "loading the plugins", ...
std::string call_name(const Config& config, PluginCall call);
// The configuration place of the plugin a call goes to ("FILE:L:C: env: "), or "".
std::string call_place(const Config& config, PluginCall call);
// " at episode 3, step 17" (1-based) when the act thread is in an episode, else "".
std::string board_position(const CallBoard& board);
// What a trial process was doing when it ended: "in env plugin 'x' step(),
// at episode 1, step 5" (and the calls other threads were in), or where it
// was between calls.
std::string where_it_was(const Config& config, const CallBoard& board);
// The line of a call that overran: "FILE:L:C: env: env plugin 'x' step()
// took longer than 2 s (experiment.call_timeout), at episode 1, step 5".
std::string overdue_message(const Config& config, const CallBoard& board, const ActiveCall& call);

}  // namespace texplore::detail
