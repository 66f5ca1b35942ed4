// ControllerProcess, online planning: jump commands with `online` set whose task the library misses are
// planned on the OnlinePlanner's worker; the loop takes the finished plan, plays it if it passed its checks,
// and hands results it no longer needs back to the worker to free (no allocation, lock or wait here).
#include "jump_ctrl/controller_process.h"

#include "jump_fsm/jump_request.h"

namespace jump::fsm {

void ControllerProcess::setOnlinePlanner(OnlinePlanner* planner) {
  online_ = planner;
  process_.online_planning = planner != nullptr;
}

void ControllerProcess::handleOnlineJump(const JumpTask& task, uint32_t seq) {
  std::string why;
  if (online_ == nullptr) {
    ctrl_.rejectJump(seq, "online planning is off (process config online_planning: false)", &why);
    return;
  }
  // An entry within the selector's accuracy lands where asked: it is played as it is.
  Selection sel;
  const bool hit = selectJumpEntry(ctrl_.config(), ctrl_.model(), ctrl_.library(), task, &sel).empty() &&
                   sel.rule != SelectionRule::kNearest;
  if (hit) {
    ctrl_.requestJump(task, seq, &why);
    return;
  }
  if (online_->busy()) {
    ctrl_.rejectJump(seq, "online planner busy with sequence " + std::to_string(process_.online_sequence), &why);
    return;
  }
  if (!ctrl_.admitOnlineJump(task, seq, &why)) return;
  online_->request({task, seq});
  process_.online_state = static_cast<int32_t>(OnlineState::kPlanning);
  process_.online_sequence = static_cast<int32_t>(seq);
  process_.online_message = "";
}

void ControllerProcess::serviceOnline() {
  if (online_ == nullptr) return;
  const OnlineProgress& p = online_->progress();
  if (process_.online_state == static_cast<int32_t>(OnlineState::kPlanning)) {
    process_.online_evaluations = p.evaluations.load(std::memory_order_relaxed);
    process_.online_best_fitness = p.best_fitness.load(std::memory_order_relaxed);
    process_.online_feasible = p.feasible.load(std::memory_order_relaxed);
  }
  OnlineResult* r = online_->take();
  if (r == nullptr) return;
  if (online_last_ != online_playing_) online_->retire(online_last_);
  online_last_ = r;
  process_.online_seconds = r->seconds;
  process_.online_message = r->message.c_str();
  if (r->passed) playOnline(r);
  else process_.online_state = static_cast<int32_t>(OnlineState::kFailed);
  publishStatus();  // the client waits for this answer
}

void ControllerProcess::playOnline(OnlineResult* r) {
  process_.online_state = static_cast<int32_t>(OnlineState::kFailed);
  if (!arming_.armed()) {
    process_.online_message = "not armed any more when the plan was ready";
    return;
  }
  std::string why;
  if (!ctrl_.playPlannedJump(r->request.task, r->request.sequence, &r->trajectory, &r->entry, &why)) {
    process_.online_message = "the controller refused the plan (last_refusal says why)";
    return;
  }
  // The controller now points at r: the plan played before can go.
  if (online_playing_ != nullptr && online_playing_ != r) online_->retire(online_playing_);
  online_playing_ = r;
  process_.online_state = static_cast<int32_t>(OnlineState::kReady);
}

}  // namespace jump::fsm
