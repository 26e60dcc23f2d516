#include "core/sim/trajectory_log.hpp"

#include <iterator>

#include <fmt/compile.h>
#include <fmt/format.h>

namespace ctrlbench {
namespace {

void append_values(std::vector<double>& data, const ConstVectorRef& v) {
  data.insert(data.end(), v.data(), v.data() + v.size());  // one capacity check, one copy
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

std::vector<std::pair<std::string, std::vector<std::string>>> TrajectoryLog::csv_column_groups(
    Eigen::Index dof, const std::vector<std::string>& state_names,
    const std::vector<std::string>& signal_names) {
  std::vector<std::pair<std::string, std::vector<std::string>>> groups;
  groups.emplace_back("t", std::vector<std::string>{"t"});
  for (const char* series : kJointSeries) {
    std::vector<std::string> columns;
    for (Eigen::Index i = 0; i < dof; ++i) columns.push_back(fmt::format("{}{}", series, i + 1));
    groups.emplace_back(series, std::move(columns));
  }
  groups.emplace_back("states", state_names);
  groups.emplace_back("signals", signal_names);
  return groups;
}

std::vector<std::string> TrajectoryLog::csv_columns() const {
  std::vector<std::string> columns;
  for (auto& [group, names] : csv_column_groups(dof_, state_names_, signal_names_)) {
    columns.insert(columns.end(), names.begin(), names.end());
  }
  return columns;
}

std::size_t TrajectoryLog::csv_size_bound() const {
  // A double's shortest round-trip text is at most 24 characters ("-2.2250738585072014e-308"),
  // and each field adds one separator; the header's names are counted as they are.
  constexpr std::size_t kFieldBound = 25;
  std::size_t header = 0;
  const auto columns = csv_columns();
  for (const auto& name : columns) header += name.size() + 1;
  return header + size() * columns.size() * kFieldBound;
}

void TrajectoryLog::append_csv(std::string& out) const {
  // Reserved once from the bound: the text never grows by reallocation (and the pages of the
  // reserve a short text does not reach are never touched).
  out.reserve(out.size() + csv_size_bound());
  const auto columns = csv_columns();
  fmt::format_to(std::back_inserter(out), "{}\n", fmt::join(columns, ","));
  // The fields in the order of csv_column_groups: q, dq, qd, dqd, e, u, u_cmd, states, signals.
  const ConstView views[] = {q(), dq(), qd(), dqd()};
  const RowMatrix e = error();
  // "{}" is the shortest text that reads back to the same double, so the CSV round-trips. The
  // format is compiled once (FMT_COMPILE), not parsed again for each of the 10^5 values. A row is
  // formed in a stack buffer and appended whole: formatting straight into the string would
  // resize (and zero) it once per field.
  fmt::memory_buffer row;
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
    out.append(row.data(), row.size());
  }
}

}  // namespace ctrlbench
