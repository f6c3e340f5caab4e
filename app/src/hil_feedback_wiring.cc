#include "hil_feedback_wiring.h"

#include <cmath>
#include <cstdio>

namespace liftsim::app {

std::unique_ptr<HilFeedback> HilFeedback::Open(
    const std::vector<std::string>& specs, const Model& model,
    std::vector<const io::CanCommandInput*> inputs_by_crane, std::string* error) {
  std::unique_ptr<HilFeedback> h(new HilFeedback());
  h->alarms_ = std::make_unique<io::CanInputAlarmSource>(std::move(inputs_by_crane));
  for (const std::string& text : specs) {
    const io::FeedbackSpecResult parsed = io::ParseFeedbackSpec(text);
    if (!parsed.ok()) {
      *error = parsed.error;
      return nullptr;
    }
    io::FeedbackSenderConfig config = parsed.spec.config;
    config.step_period_ns = std::llround(model.dt_s * 1e9);
    if (const std::string problem =
            io::CheckFeedbackConfig(config, static_cast<int>(model.cranes.size()));
        !problem.empty()) {
      *error = "CAN feedback spec '" + text + "': " + problem;
      return nullptr;
    }
    std::string why;
    std::unique_ptr<io::CanTransmitter> tx =
        io::OpenCanTransmitter(parsed.spec.transport, {}, &why);
    if (!tx) {
      *error = "CAN feedback: " + why;
      return nullptr;
    }
    std::vector<std::unique_ptr<io::CanTransmitter>> transmitters;
    transmitters.push_back(std::move(tx));
    h->specs_.push_back(text);
    h->senders_.push_back(
        std::make_unique<io::FeedbackSender>(config, std::move(transmitters), h->alarms_.get()));
  }
  return h;
}

void HilFeedback::AddTo(Executive* exec) {
  for (auto& s : senders_)
    exec->AddSink(s.get(), s->Decimation(), /*lossless=*/true);
}

void HilFeedback::Start() {
  for (auto& s : senders_)
    s->Start();
}

bool HilFeedback::Stop(std::string* error) {
  bool ok = true;
  for (auto& s : senders_) {
    if (!s->Stop()) {
      ok = false;
      if (!error->empty()) *error += "; ";
      *error += s->last_error();
    }
  }
  return ok;
}

std::vector<std::string> HilFeedback::ReportLines() const {
  std::vector<std::string> lines;
  for (std::size_t i = 0; i < senders_.size(); ++i) {
    const io::FeedbackSenderCounters c = senders_[i]->counters();
    const io::CanTransmitterCounters t = senders_[i]->transmitters().front()->counters();
    char buf[512];
    std::snprintf(
        buf, sizeof buf,
        "CAN feedback %s: %llu frames sent (angles %llu, hoist %llu, load %llu, status "
        "%llu), %llu dropped, ring full %llu times",
        specs_[i].c_str(), static_cast<unsigned long long>(t.frames_sent),
        static_cast<unsigned long long>(c.frames[0]), static_cast<unsigned long long>(c.frames[1]),
        static_cast<unsigned long long>(c.frames[2]), static_cast<unsigned long long>(c.frames[3]),
        static_cast<unsigned long long>(t.frames_dropped),
        static_cast<unsigned long long>(c.ring_full));
    lines.emplace_back(buf);
  }
  return lines;
}

nlohmann::json HilFeedback::Json() const {
  nlohmann::json a = nlohmann::json::array();
  for (std::size_t i = 0; i < senders_.size(); ++i) {
    const io::FeedbackSenderCounters c = senders_[i]->counters();
    const io::CanTransmitterCounters t = senders_[i]->transmitters().front()->counters();
    const io::FeedbackSenderConfig& config = senders_[i]->config();
    nlohmann::json frames = nlohmann::json::object();
    for (io::FeedbackFrame f : io::kAllFeedbackFrames) {
      const auto k = static_cast<std::size_t>(f);
      frames[io::FeedbackFrameName(f)] = {{"encoded", c.frames[k]},
                                          {"period_ms", config.period_ns[k] * 1e-6}};
    }
    a.push_back({{"spec", specs_[i]},
                 {"source_address", config.source_address},
                 {"samples", c.samples},
                 {"ring_full", c.ring_full},
                 {"frames", frames},
                 {"frames_sent", t.frames_sent},
                 {"frames_dropped", t.frames_dropped},
                 {"send_errors", c.send_errors}});
  }
  return a;
}

}  // namespace liftsim::app
