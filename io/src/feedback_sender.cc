#include "liftsim/io/feedback_sender.h"

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <span>
#include <utility>

namespace liftsim::io {
namespace {

constexpr double kMaxFeedbackRateHz = 1000.0;

std::string HzText(std::int64_t period_ns) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g Hz", 1e9 / static_cast<double>(period_ns));
  return buf;
}

bool ParseUnsigned(std::string_view s, unsigned* value) {
  int base = 10;
  if (s.starts_with("0x") || s.starts_with("0X")) {
    s.remove_prefix(2);
    base = 16;
  }
  if (s.empty()) return false;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), *value, base);
  return ec == std::errc() && end == s.data() + s.size();
}

bool ParseRate(std::string_view s, double* hz) {
  if (s.empty()) return false;
  // std::from_chars for double is in libstdc++ 11+.
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), *hz);
  return ec == std::errc() && end == s.data() + s.size() && std::isfinite(*hz);
}

}  // namespace

// --- configuration -----------------------------------------------------------------------------

std::string CheckFeedbackConfig(const FeedbackSenderConfig& c, int num_cranes) {
  if (c.step_period_ns <= 0) return "the step period must be positive";
  const int cranes = num_cranes < 1 ? 1 : num_cranes;
  if (static_cast<int>(c.source_address) + cranes - 1 > kMaxFeedbackSourceAddress) {
    return "source address " + std::to_string(c.source_address) + " for " + std::to_string(cranes) +
           " crane(s) leaves the range 0..253 (crane i sends from " + "source address + i)";
  }
  for (FeedbackFrame f : kAllFeedbackFrames) {
    const auto i = static_cast<std::size_t>(f);
    if (c.priority[i] > 7) {
      return std::string(FeedbackFrameName(f)) + ": priority " + std::to_string(c.priority[i]) +
             " is out of 0..7";
    }
    if (c.period_ns[i] < 0) return std::string(FeedbackFrameName(f)) + ": negative period";
    if (c.period_ns[i] > 0 && c.period_ns[i] < c.step_period_ns) {
      return std::string(FeedbackFrameName(f)) + ": rate " + HzText(c.period_ns[i]) +
             " is above the loop rate " + HzText(c.step_period_ns);
    }
  }
  return "";
}

FeedbackSpecResult ParseFeedbackSpec(std::string_view text, CanSpecOptions options) {
  FeedbackSpecResult result;
  result.spec.text = std::string(text);
  const auto fail = [&](const std::string& why) {
    result.error = "CAN feedback spec '" + std::string(text) + "': " + why;
    return result;
  };
  const std::size_t question = text.find('?');
  const std::string_view transport = text.substr(0, question);
  const CanSpecResult parsed = ParseCanSpec(transport, options);
  if (!parsed.ok()) {
    result.error = parsed.error;
    return result;
  }
  result.spec.transport = parsed.spec;
  if (parsed.spec.kind == CanSpecKind::kUdp && parsed.spec.port == 0) {
    return fail("port 0: a UDP destination needs a port in 1..65535");
  }
  FeedbackSenderConfig& config = result.spec.config;
  if (question == std::string_view::npos) return result;
  std::string_view rest = text.substr(question + 1);
  if (rest.empty()) return fail("expected KEY=VALUE after '?'");
  while (!rest.empty()) {
    const std::size_t amp = rest.find('&');
    const std::string_view item = rest.substr(0, amp);
    rest = amp == std::string_view::npos ? std::string_view() : rest.substr(amp + 1);
    const std::size_t eq = item.find('=');
    if (eq == std::string_view::npos) {
      return fail("expected KEY=VALUE, got '" + std::string(item) + "'");
    }
    const std::string_view key = item.substr(0, eq);
    const std::string_view value = item.substr(eq + 1);
    if (key == "sa") {
      unsigned sa = 0;
      if (!ParseUnsigned(value, &sa) || sa > kMaxFeedbackSourceAddress) {
        return fail("sa '" + std::string(value) + "' is not a source address in 0..253");
      }
      config.source_address = static_cast<std::uint8_t>(sa);
    } else if (key == "rate" || key == "status-rate") {
      double hz = 0.0;
      if (!ParseRate(value, &hz) || hz < 0.0 || hz > kMaxFeedbackRateHz) {
        return fail(std::string(key) + " '" + std::string(value) +
                    "' is not a rate in 0..1000 Hz (0: not sent)");
      }
      const std::int64_t period = hz > 0.0 ? std::llround(1e9 / hz) : 0;
      if (key == "rate") {
        for (FeedbackFrame f :
             {FeedbackFrame::kAngles, FeedbackFrame::kHoist, FeedbackFrame::kLoad}) {
          config.period_ns[static_cast<std::size_t>(f)] = period;
        }
      } else {
        config.period_ns[static_cast<std::size_t>(FeedbackFrame::kStatus)] = period;
      }
    } else {
      return fail("unknown key '" + std::string(key) + "' (expected sa, rate or status-rate)");
    }
  }
  return result;
}

// --- alarms ------------------------------------------------------------------------------------

FeedbackAlarms CanInputAlarmSource::JoystickAlarms(int crane) const noexcept {
  FeedbackAlarms a;
  if (crane < 0 || static_cast<std::size_t>(crane) >= inputs_.size() ||
      inputs_[static_cast<std::size_t>(crane)] == nullptr) {
    return a;  // not available
  }
  const bool tripped = inputs_[static_cast<std::size_t>(crane)]->counters().watchdog_tripped;
  a.joystick_lost = tripped ? kStatusOn : kStatusOff;
  a.neutral_hold = tripped ? kStatusOn : kStatusOff;
  return a;
}

// --- scheduler ---------------------------------------------------------------------------------

FeedbackScheduler::FeedbackScheduler(const FeedbackSenderConfig& config) : config_(config) {}

int FeedbackScheduler::Due(const FeedbackSample& sample,
                           std::array<TimedCanFrame, kMaxFramesPerSample>* out) {
  std::array<bool, kFeedbackFrameCount> due{};
  for (FeedbackFrame f : kAllFeedbackFrames) {
    const auto i = static_cast<std::size_t>(f);
    const std::int64_t period = config_.period_ns[i];
    if (period <= 0 || sample.time_ns < next_due_ns_[i]) continue;
    due[i] = true;
    // The next slot of the grid k * period after this sample's time.
    next_due_ns_[i] = (sample.time_ns / period + 1) * period;
  }
  int n = 0;
  const int cranes = sample.num_cranes < 0            ? 0
                     : sample.num_cranes > kMaxCranes ? kMaxCranes
                                                      : sample.num_cranes;
  for (int c = 0; c < cranes; ++c) {
    const auto sa = static_cast<std::uint8_t>(config_.source_address + c);
    for (FeedbackFrame f : kAllFeedbackFrames) {
      const auto i = static_cast<std::size_t>(f);
      if (!due[i]) continue;
      (*out)[static_cast<std::size_t>(n++)] =
          TimedCanFrame{EncodeFeedbackFrame(f, sample.cranes[static_cast<std::size_t>(c)], sa,
                                            config_.priority[i]),
                        sample.time_ns};
    }
  }
  return n;
}

// --- sender ------------------------------------------------------------------------------------

FeedbackSender::FeedbackSender(FeedbackSenderConfig config,
                               std::vector<std::unique_ptr<CanTransmitter>> transmitters,
                               const FeedbackAlarmSource* alarms)
    : config_(config),
      transmitters_(std::move(transmitters)),
      alarms_(alarms),
      ring_(std::make_unique<Ring>()),
      current_(std::make_unique<FeedbackSample>()),
      scheduler_(config) {
  for (auto& f : frames_)
    f.store(0, std::memory_order_relaxed);
}

FeedbackSender::~FeedbackSender() {
  Stop();
}

bool FeedbackSender::Publish(const Snapshot& snapshot) noexcept {
  const Outputs& o = snapshot.outputs;
  FeedbackSample& s = publish_scratch_;
  s.step = o.step;
  s.time_ns = o.step * config_.step_period_ns;
  s.num_cranes = o.num_cranes < 0 ? 0 : (o.num_cranes > kMaxCranes ? kMaxCranes : o.num_cranes);
  for (int c = 0; c < s.num_cranes; ++c) {
    const FeedbackAlarms alarms =
        alarms_ != nullptr ? alarms_->JoystickAlarms(c) : FeedbackAlarms{};
    s.cranes[static_cast<std::size_t>(c)] =
        CraneFeedbackFromOutputs(o.cranes[static_cast<std::size_t>(c)], c, s.time_ns, alarms);
  }
  return ring_->TryPush(s);
}

std::int64_t FeedbackSender::Decimation() const {
  if (config_.step_period_ns <= 0) return 1;
  std::int64_t g = 0;
  for (std::int64_t p : config_.period_ns) {
    if (p <= 0) continue;
    if (p % config_.step_period_ns != 0) return 1;
    g = std::gcd(g, p / config_.step_period_ns);
  }
  return g > 0 ? g : 1;
}

void FeedbackSender::Start() {
  if (thread_.joinable() || stopped_) return;
  stop_.store(false, std::memory_order_relaxed);
  thread_ = std::thread([this] { Run(); });
}

bool FeedbackSender::Stop() {
  if (stopped_) return close_ok_;
  stopped_ = true;
  stop_.store(true, std::memory_order_release);
  if (thread_.joinable()) {
    thread_.join();
  } else {
    while (Drain()) {
    }
  }
  for (auto& t : transmitters_) {
    std::string error;
    if (!t->Close(&error)) {
      close_ok_ = false;
      SetError(error);
    }
  }
  return close_ok_;
}

void FeedbackSender::Run() {
  // Polling costs a wake-up each time (noticeable in an emulated guest): a quarter of the
  // interval at which samples arrive is prompt enough for frames of that period.
  std::int64_t idle_us = config_.idle_sleep_us;
  if (idle_us <= 0) {
    idle_us = std::clamp<std::int64_t>(Decimation() * config_.step_period_ns / 4000, 500, 5000);
  }
  const auto idle = std::chrono::microseconds(idle_us);
  for (;;) {
    const bool stopping = stop_.load(std::memory_order_acquire);
    if (Drain()) continue;
    if (stopping) break;  // the ring was empty after the stop request: everything is sent
    std::this_thread::sleep_for(idle);
  }
}

bool FeedbackSender::Drain() {
  if (!ring_->TryPop(current_.get())) return false;
  samples_.fetch_add(1, std::memory_order_relaxed);
  Process(*current_);
  return true;
}

void FeedbackSender::Process(const FeedbackSample& sample) {
  const int n = scheduler_.Due(sample, &due_);
  if (n == 0) return;
  for (int i = 0; i < n; ++i) {
    FeedbackFrame kind;
    if (FeedbackFrameOfId(due_[static_cast<std::size_t>(i)].frame.id, &kind)) {
      frames_[static_cast<std::size_t>(kind)].fetch_add(1, std::memory_order_relaxed);
    }
  }
  const std::span<const TimedCanFrame> frames(due_.data(), static_cast<std::size_t>(n));
  for (auto& t : transmitters_) {
    std::string error;
    if (!t->Send(frames, &error)) {
      send_errors_.fetch_add(1, std::memory_order_relaxed);
      SetError(error);
    }
  }
}

void FeedbackSender::SetError(const std::string& error) {
  const std::lock_guard<std::mutex> lock(error_mutex_);
  last_error_ = error;
}

std::string FeedbackSender::last_error() const {
  const std::lock_guard<std::mutex> lock(error_mutex_);
  return last_error_;
}

FeedbackSenderCounters FeedbackSender::counters() const {
  FeedbackSenderCounters c;
  c.samples = samples_.load(std::memory_order_relaxed);
  c.ring_full = ring_->overflow_count();
  for (std::size_t i = 0; i < c.frames.size(); ++i)
    c.frames[i] = frames_[i].load(std::memory_order_relaxed);
  c.send_errors = send_errors_.load(std::memory_order_relaxed);
  return c;
}

}  // namespace liftsim::io
