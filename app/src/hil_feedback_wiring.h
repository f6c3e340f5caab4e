#pragma once
// `liftsim run --can-feedback SPEC`: the HIL feedback senders (io/feedback_sender.h), one per SPEC,
// wired to the executive as lossless sinks (complete logs in fast mode; in realtime mode a full
// ring drops the snapshot and the executive counts it).

#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "liftsim/io/can_command_input.h"
#include "liftsim/io/feedback_sender.h"
#include "liftsim/rt_core/executive.h"
#include "liftsim/rt_core/model.h"

namespace liftsim::app {

class HilFeedback {
 public:
  // Parses and opens every SPEC (docs/can.md: SPEC[?sa=N&rate=HZ&status-rate=HZ]). Crane i's
  // joystick alarms come from inputs_by_crane[i] (may be shorter than the cranes, or hold
  // nullptr). nullptr with a one-line reason naming the spec on failure.
  static std::unique_ptr<HilFeedback> Open(const std::vector<std::string>& specs,
                                           const Model& model,
                                           std::vector<const io::CanCommandInput*> inputs_by_crane,
                                           std::string* error);

  void AddTo(Executive* exec);
  void Start();
  // Sends what is queued, closes the transmitters. False (with the reasons) on a write error.
  bool Stop(std::string* error);

  // One line per sender for the run report, and the summary JSON array.
  std::vector<std::string> ReportLines() const;
  nlohmann::json Json() const;

 private:
  HilFeedback() = default;

  std::unique_ptr<io::CanInputAlarmSource> alarms_;
  std::vector<std::string> specs_;
  std::vector<std::unique_ptr<io::FeedbackSender>> senders_;
};

}  // namespace liftsim::app
