#include "csv_sink.h"

#include <cerrno>
#include <cstring>

namespace liftsim::app {
namespace {

void Append(double v, std::string* line) {
  char buf[32];
  const int n = std::snprintf(buf, sizeof buf, ",%.17g", v);
  line->append(buf, static_cast<std::size_t>(n));
}

}  // namespace

std::vector<std::string> CsvColumns(const Model& model) {
  std::vector<std::string> c{"step", "t_s"};
  auto add = [&c](const std::string& id, std::initializer_list<const char*> names) {
    for (const char* n : names)
      c.push_back(id + "." + n);
  };
  for (const VesselModel& v : model.vessels) {
    add(v.id, {"x_m", "y_m", "z_m", "roll_rad", "pitch_rad", "yaw_rad", "wave_eta_m"});
  }
  for (const CraneModel& cr : model.cranes) {
    if (cr.kind == CraneKind::kGantry) {
      add(cr.id, {"travel_m", "trolley_m", "paid_out_m", "tension_N", "tip_x_m", "tip_y_m",
                  "tip_z_m", "travel_cmd", "trolley_cmd", "hoist_cmd"});
    } else {
      add(cr.id, {"slew_rad", "luff_rad", "paid_out_m", "tension_N", "tip_x_m", "tip_y_m",
                  "tip_z_m", "slew_cmd", "luff_cmd", "hoist_cmd"});
    }
  }
  for (const PayloadModel& p : model.payloads) {
    add(p.id, {"x_m", "y_m", "z_m", "roll_rad", "pitch_rad", "yaw_rad"});
  }
  return c;
}

void FormatCsvRow(const Model& model, const Outputs& o, std::string* line) {
  char buf[32];
  line->append(buf, static_cast<std::size_t>(
                        std::snprintf(buf, sizeof buf, "%lld", static_cast<long long>(o.step))));
  Append(o.time_s, line);
  for (std::size_t k = 0; k < model.vessels.size(); ++k) {
    const VesselOutputs& v = o.vessels[k];
    for (int i = 0; i < 3; ++i)
      Append(v.X_WV.p_AB(i), line);
    Append(v.rpy_WV.roll_rad, line);
    Append(v.rpy_WV.pitch_rad, line);
    Append(v.rpy_WV.yaw_rad, line);
    Append(v.wave_elevation_m, line);
  }
  for (std::size_t i = 0; i < model.cranes.size(); ++i) {
    const CraneOutputs& c = o.cranes[i];
    const bool gantry = model.cranes[i].kind == CraneKind::kGantry;
    Append(gantry ? c.travel_m : c.slew_rad, line);
    Append(gantry ? c.trolley_m : c.luff_rad, line);
    Append(c.paid_out_m, line);
    Append(c.tension_N, line);
    for (int j = 0; j < 3; ++j)
      Append(c.p_WT(j), line);
    Append(gantry ? c.command.travel : c.command.slew, line);
    Append(gantry ? c.command.trolley : c.command.luff, line);
    Append(c.command.hoist, line);
  }
  for (std::size_t j = 0; j < model.payloads.size(); ++j) {
    const PayloadOutputs& p = o.payloads[j];
    for (int i = 0; i < 3; ++i)
      Append(p.X_WL.p_AB(i), line);
    Append(p.rpy_WL.roll_rad, line);
    Append(p.rpy_WL.pitch_rad, line);
    Append(p.rpy_WL.yaw_rad, line);
  }
  line->push_back('\n');
}

CsvWriter::CsvWriter(const Model& model, const std::string& path) : model_(model), path_(path) {
  file_ = std::fopen(path.c_str(), "w");
  if (file_ == nullptr) {
    error_ = "cannot write CSV file " + path + ": " + std::strerror(errno);
    return;
  }
  std::string header;
  for (const std::string& c : CsvColumns(model)) {
    if (!header.empty()) header.push_back(',');
    header += c;
  }
  header.push_back('\n');
  if (std::fputs(header.c_str(), file_) < 0) failed_ = true;
}

CsvWriter::~CsvWriter() {
  Close();
}

void CsvWriter::Write(const Outputs& outputs) {
  if (file_ == nullptr) return;
  line_.clear();
  FormatCsvRow(model_, outputs, &line_);
  if (std::fwrite(line_.data(), 1, line_.size(), file_) != line_.size()) failed_ = true;
  ++rows_;
}

bool CsvWriter::Close() {
  if (file_ == nullptr) return error_.empty();
  if (std::fclose(file_) != 0) failed_ = true;
  file_ = nullptr;
  if (failed_ && error_.empty()) error_ = "error while writing CSV file " + path_;
  return !failed_;
}

}  // namespace liftsim::app
