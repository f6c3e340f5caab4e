#pragma once
// A simulated crane console for the demo: a thread that sends SAE J1939 BJM1 (slew, luff) and
// BJM2 (hoist) frames every 20 ms over the cannelloni UDP tunnel to 127.0.0.1, following a fixed
// script of stick movements that repeats every 40 s.

#include <atomic>
#include <cstdint>
#include <string>
#include <thread>

namespace liftsim::app {

struct StickPosition {
  double bjm1_x = 0.0;  // slew stick right > 0
  double bjm1_y = 0.0;  // luff stick forward > 0
  double bjm2_y = 0.0;  // hoist stick forward > 0 (lower)
};

// The demo script at time t since the start [s].
StickPosition DemoStickScript(double t_s);

class DemoJoystick {
 public:
  explicit DemoJoystick(std::uint16_t port) : port_(port) {}
  ~DemoJoystick();  // Stop()
  bool Start(std::string* error);
  void Stop();
  std::uint64_t frames_sent() const { return frames_sent_.load(); }

 private:
  std::uint16_t port_;
  std::atomic<bool> stop_{false};
  std::atomic<std::uint64_t> frames_sent_{0};
  std::thread thread_;
};

}  // namespace liftsim::app
