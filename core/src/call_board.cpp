#include "call_board.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>

namespace texplore::detail {

uint64_t steady_now_ns() {
  const auto d = std::chrono::steady_clock::now().time_since_epoch();
  return static_cast<uint64_t>(std::chrono::duration_cast<std::chrono::nanoseconds>(d).count());
}

void reset_board(CallBoard& board, double call_timeout_seconds) {
  const double ns = call_timeout_seconds > 0 ? std::ceil(call_timeout_seconds * 1e9) : 0;
  board.timeout_ns.store(static_cast<uint64_t>(ns));
  board.episode.store(CallBoard::kNowhere);
  board.step.store(0);
  board.stop.store(false);
  for (CallSlot& s : board.slots) {
    s.started_ns.store(0);
    s.budget_ns.store(0);
    s.call.store(static_cast<uint32_t>(PluginCall::none));
  }
}

CallScope::CallScope(CallBoard* board, uint32_t slot, PluginCall call, uint64_t budget_ns)
    : slot_(board && slot < kCallSlots ? &board->slots[slot] : nullptr) {
  if (!slot_) return;
  // The call and its budget first, the start last: a reader that sees the
  // start sees the call it belongs to (see active_calls()).
  slot_->call.store(static_cast<uint32_t>(call), std::memory_order_relaxed);
  slot_->budget_ns.store(budget_ns, std::memory_order_relaxed);
  slot_->started_ns.store(steady_now_ns() | 1, std::memory_order_release);
}

CallScope::~CallScope() {
  if (slot_) slot_->started_ns.store(0, std::memory_order_release);
}

void mark_position(CallBoard* board, uint32_t episode, uint32_t step) {
  if (!board) return;
  board->episode.store(episode, std::memory_order_relaxed);
  board->step.store(step, std::memory_order_relaxed);
}

std::vector<ActiveCall> active_calls(const CallBoard& board) {
  std::vector<ActiveCall> out;
  for (uint32_t i = 0; i < kCallSlots; ++i) {
    const CallSlot& s = board.slots[i];
    const uint64_t started = s.started_ns.load(std::memory_order_acquire);
    if (!started) continue;
    ActiveCall c;
    c.slot = i;
    c.call = static_cast<PluginCall>(s.call.load(std::memory_order_relaxed));
    c.budget_ns = s.budget_ns.load(std::memory_order_relaxed);
    c.started_ns = started;
    // A call that ended and another began meanwhile would pair the new call
    // with the old start: read the start again and keep only a stable pair.
    if (s.started_ns.load(std::memory_order_acquire) != started) continue;
    out.push_back(c);
  }
  return out;
}

ActiveCall overdue_call(const CallBoard& board, uint64_t now_ns) {
  const uint64_t timeout = board.timeout_ns.load();
  if (!timeout) return {};
  for (const ActiveCall& c : active_calls(board))
    if (now_ns > c.started_ns && now_ns - c.started_ns > timeout + c.budget_ns) return c;
  return {};
}

namespace {

enum class Part { none, env, model, planner, explorer };

Part part_of(PluginCall call) {
  switch (call) {
    case PluginCall::env_seed_experiences:
    case PluginCall::env_reset:
    case PluginCall::env_step:
    case PluginCall::env_realtime_start:
    case PluginCall::env_realtime_submit:
    case PluginCall::env_realtime_wait:
    case PluginCall::env_realtime_stop: return Part::env;
    case PluginCall::model_copy:
    case PluginCall::model_update: return Part::model;
    case PluginCall::planner_plan:
    case PluginCall::planner_action_values:
    case PluginCall::planner_model_changed:
    case PluginCall::planner_observe:
    case PluginCall::planner_episode_end: return Part::planner;
    case PluginCall::explorer_choose:
    case PluginCall::explorer_episode_end:
    case PluginCall::explorer_observe:
    case PluginCall::explorer_act:
    case PluginCall::explorer_view_member:
    case PluginCall::explorer_strategies: return Part::explorer;
    default: return Part::none;
  }
}

const char* function_of(PluginCall call) {
  switch (call) {
    case PluginCall::env_seed_experiences: return "seed_experiences()";
    case PluginCall::env_reset: return "reset()";
    case PluginCall::env_step: return "step()";
    case PluginCall::env_realtime_start: return "realtime_start()";
    case PluginCall::env_realtime_submit: return "realtime_submit()";
    case PluginCall::env_realtime_wait: return "realtime_wait()";
    case PluginCall::env_realtime_stop: return "realtime_stop()";
    case PluginCall::model_copy: return "copy()";
    case PluginCall::model_update: return "update()";
    case PluginCall::planner_plan: return "plan()";
    case PluginCall::planner_action_values: return "action_values()";
    case PluginCall::planner_model_changed: return "model_changed()";
    case PluginCall::planner_observe: return "observe()";
    case PluginCall::planner_episode_end: return "episode_end()";
    case PluginCall::explorer_choose: return "choose()";
    case PluginCall::explorer_episode_end: return "episode_end()";
    case PluginCall::explorer_observe: return "observe()";
    case PluginCall::explorer_act: return "act()";
    case PluginCall::explorer_view_member: return "the model view's member";
    case PluginCall::explorer_strategies: return "the strategies' weights";
    case PluginCall::load_plugins: return "loading the plugins";
    case PluginCall::create_agent: return "creating the agent (env, model, planner, explorer)";
    case PluginCall::destroy_agent: return "destroying the agent";
    case PluginCall::none: break;
  }
  return "no plugin call";
}

const PluginChoice* choice_of(const Config& config, Part part) {
  switch (part) {
    case Part::env: return &config.env;
    case Part::model: return &config.model;
    case Part::planner: return &config.planner;
    case Part::explorer: return &config.explorer;
    case Part::none: break;
  }
  return nullptr;
}

const char* part_name(Part part) {
  switch (part) {
    case Part::env: return "env";
    case Part::model: return "model";
    case Part::planner: return "planner";
    case Part::explorer: return "explorer";
    case Part::none: break;
  }
  return "";
}

std::string seconds_text(double s) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%g s", s);
  return buf;
}

}  // namespace

std::string call_name(const Config& config, PluginCall call) {
  const Part part = part_of(call);
  const PluginChoice* choice = choice_of(config, part);
  if (!choice) return function_of(call);
  return std::string(part_name(part)) + " plugin '" + choice->name + "' " + function_of(call);
}

std::string call_place(const Config& config, PluginCall call) {
  const PluginChoice* choice = choice_of(config, part_of(call));
  if (!choice || choice->location.empty()) return "";
  return choice->location + ": " + choice->path + ": ";
}

std::string board_position(const CallBoard& board) {
  const uint32_t episode = board.episode.load();
  if (episode == CallBoard::kNowhere) return "";
  const uint32_t step = board.step.load();
  if (step == CallBoard::kNowhere) return " at the reset of episode " + std::to_string(episode + 1);
  return " at episode " + std::to_string(episode + 1) + ", step " + std::to_string(step + 1);
}

std::string where_it_was(const Config& config, const CallBoard& board) {
  const std::vector<ActiveCall> calls = active_calls(board);
  if (calls.empty()) {
    const auto last = static_cast<PluginCall>(board.slots[kActSlot].call.load());
    if (last == PluginCall::none) return "before its first plugin call";
    return "outside any plugin call (the last one was " + call_name(config, last) + ")" + board_position(board);
  }
  // The act thread's call first: it is where the trial's position is.
  std::string text = "in " + call_name(config, calls.front().call) + board_position(board);
  std::vector<PluginCall> others;
  for (size_t i = 1; i < calls.size(); ++i) {
    bool seen = calls[i].call == calls.front().call;
    for (PluginCall o : others) seen = seen || o == calls[i].call;
    if (!seen) others.push_back(calls[i].call);
  }
  for (size_t i = 0; i < others.size(); ++i)
    text += (i == 0 ? " (other threads were in " : ", ") + call_name(config, others[i]);
  if (!others.empty()) text += ")";
  return text;
}

std::string overdue_message(const Config& config, const CallBoard& board, const ActiveCall& call) {
  const double timeout = static_cast<double>(board.timeout_ns.load()) / 1e9;
  std::string text = call_place(config, call.call) + call_name(config, call.call) + " took longer than " +
                     seconds_text(timeout) + " (experiment.call_timeout";
  if (call.budget_ns) text += ", on top of its " + seconds_text(static_cast<double>(call.budget_ns) / 1e9) + " budget";
  text += ")";
  if (call.slot == kActSlot) text += board_position(board);
  return text;
}

}  // namespace texplore::detail
