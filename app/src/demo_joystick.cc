#include "demo_joystick.h"

#include <array>
#include <chrono>
#include <cmath>
#include <memory>

#include "liftsim/io/bjm.h"
#include "liftsim/io/j1939.h"
#include "liftsim/io/udp_transport.h"

namespace liftsim::app {

// 0-4 s centred; 4-12 s slew right half speed; 12-18 s hoist up (stick back); 18-24 s boom up
// (stick back); 24-30 s slew left; 30-36 s lower; 36-40 s centred.
StickPosition DemoStickScript(double t_s) {
  const double t = std::fmod(t_s, 40.0);
  StickPosition p;
  if (t >= 4.0 && t < 12.0) p.bjm1_x = 0.5;
  if (t >= 12.0 && t < 18.0) p.bjm2_y = -0.6;
  if (t >= 18.0 && t < 24.0) p.bjm1_y = -0.5;
  if (t >= 24.0 && t < 30.0) p.bjm1_x = -0.5;
  if (t >= 30.0 && t < 36.0) p.bjm2_y = 0.6;
  return p;
}

DemoJoystick::~DemoJoystick() {
  Stop();
}

bool DemoJoystick::Start(std::string* error) {
  io::UdpSenderOptions options;
  options.port = port_;
  auto sender = std::make_shared<io::CannelloniUdpSender>(options);
  if (!sender->Open(error)) return false;
  thread_ = std::thread([this, sender] {
    constexpr std::uint8_t kSourceAddress = 0x33;
    const auto start = std::chrono::steady_clock::now();
    auto next = start;
    while (!stop_.load()) {
      const double t =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      const StickPosition p = DemoStickScript(t);
      const std::array<io::CanFrame, 2> frames{
          io::EncodeBjmFrame(io::kPgnBjm1, kSourceAddress,
                             io::BjmFieldsFromAxes(p.bjm1_x, p.bjm1_y)),
          io::EncodeBjmFrame(io::kPgnBjm2, kSourceAddress, io::BjmFieldsFromAxes(0.0, p.bjm2_y))};
      std::string ignored;
      if (sender->Send(frames, &ignored)) frames_sent_ += frames.size();
      next += std::chrono::milliseconds(20);
      std::this_thread::sleep_until(next);
    }
  });
  return true;
}

void DemoJoystick::Stop() {
  stop_.store(true);
  if (thread_.joinable()) thread_.join();
}

}  // namespace liftsim::app
