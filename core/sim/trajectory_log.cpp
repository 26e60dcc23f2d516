#include "core/sim/trajectory_log.hpp"

#include <ostream>

#include <fmt/compile.h>
#include <fmt/format.h>
#include <fmt/ostream.h>

namespace ctrlbench {
namespace {

void append_values(std::vector<double>& data, const ConstVectorRef& v) {
  for (Eigen::Index i = 0; i < v.size(); ++i) data.push_back(v[i]);
}

}  // namespace

TrajectoryLog::TrajectoryLog(Eigen::Index dof, std::vector<std::string> state_names,
                             std::vector<std::string> signal_names, std::size_t expected_samples)
    : dof_(dof), state_names_(std::move(state_names)), signal_names_(std::move(signal_names)) {
  const auto n = static_cast<std::size_t>(dof);
  time_.reserve(expected_samples);
  for (auto* v : {&q_, &dq_, &qd_, &dqd_, &u_, &u_cmd_}) v->reserve(expected_samples * n);
  state_.reserve(expected_samples * state_names_.size());
  signals_.reserve(expected_samples * signal_names_.size());
}

void TrajectoryLog::append(double t, const ConstVectorRef& q, const ConstVectorRef& dq,
                           const ReferenceSample& reference, const ConstVectorRef& torque,
                           const ConstVectorRef& commanded_torque,
                           const ConstVectorRef& controller_state, const ConstVectorRef& signals) {
  time_.push_back(t);
  append_values(q_, q);
  append_values(dq_, dq);
  append_values(qd_, reference.qd);
  append_values(dqd_, reference.dqd);
  append_values(u_, torque);
  append_values(u_cmd_, commanded_torque);
  append_values(state_, controller_state);
  append_values(signals_, signals);
}

TrajectoryLog::RowMatrix TrajectoryLog::error() const { return q() - qd(); }

std::vector<std::string> TrajectoryLog::csv_columns() const {
  std::vector<std::string> columns{"t"};
  for (const char* group : {"q", "dq", "qd", "dqd", "e", "u", "u_cmd"}) {
    for (Eigen::Index i = 0; i < dof_; ++i) columns.push_back(fmt::format("{}{}", group, i + 1));
  }
  columns.insert(columns.end(), state_names_.begin(), state_names_.end());
  columns.insert(columns.end(), signal_names_.begin(), signal_names_.end());
  return columns;
}

void TrajectoryLog::write_csv(std::ostream& out) const {
  const auto columns = csv_columns();
  fmt::print(out, "{}\n", fmt::join(columns, ","));
  const ConstView views[] = {q(), dq(), qd(), dqd()};
  const RowMatrix e = error();
  fmt::memory_buffer row;
  // "{}" is the shortest text that reads back to the same double, so the CSV round-trips. The
  // format is compiled once (FMT_COMPILE), not parsed again for each of the 10^5 values.
  const auto field = [&row](double value) {
    fmt::format_to(fmt::appender(row), FMT_COMPILE(",{}"), value);
  };
  for (std::size_t k = 0; k < size(); ++k) {
    const auto r = static_cast<Eigen::Index>(k);
    row.clear();
    fmt::format_to(fmt::appender(row), FMT_COMPILE("{}"), time_[k]);
    for (const auto& v : views) {
      for (Eigen::Index i = 0; i < v.cols(); ++i) field(v(r, i));
    }
    for (Eigen::Index i = 0; i < dof_; ++i) field(e(r, i));
    for (const auto& v : {torque(), commanded_torque(), controller_state(), signals()}) {
      for (Eigen::Index i = 0; i < v.cols(); ++i) field(v(r, i));
    }
    row.push_back('\n');
    out.write(row.data(), static_cast<std::streamsize>(row.size()));
  }
}

}  // namespace ctrlbench
