// The logged time series of one run: samples at the log period, u aligned with the state samples
// (the torque applied from that instant on, never a value from an inner Runge-Kutta stage).
// Storage is reserved up front, so appending a sample during the run allocates nothing.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "core/types.hpp"

namespace ctrlbench {

class TrajectoryLog {
 public:
  using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  using ConstView = Eigen::Map<const RowMatrix>;

  TrajectoryLog(Eigen::Index dof, std::vector<std::string> state_names,
                std::vector<std::string> signal_names, std::size_t expected_samples);

  /// Appends one sample; allocation-free while size() < the expected sample count.
  /// `torque` is what the actuators applied, `commanded_torque` what the controller asked for
  /// (they differ only at an actuator limit).
  void append(double t, const ConstVectorRef& q, const ConstVectorRef& dq,
              const ReferenceSample& reference, const ConstVectorRef& torque,
              const ConstVectorRef& commanded_torque, const ConstVectorRef& controller_state,
              const ConstVectorRef& signals);

  std::size_t size() const { return time_.size(); }
  Eigen::Index dof() const { return dof_; }
  const std::vector<double>& time() const { return time_; }
  ConstView q() const { return view(q_, dof_); }
  ConstView dq() const { return view(dq_, dof_); }
  ConstView qd() const { return view(qd_, dof_); }
  ConstView dqd() const { return view(dqd_, dof_); }
  ConstView torque() const { return view(u_, dof_); }
  ConstView commanded_torque() const { return view(u_cmd_, dof_); }
  ConstView controller_state() const { return view(state_, state_count()); }
  ConstView signals() const { return view(signals_, signal_count()); }
  /// Tracking error e = q - qd, one row per sample.
  RowMatrix error() const;

  Eigen::Index state_count() const { return static_cast<Eigen::Index>(state_names_.size()); }
  Eigen::Index signal_count() const { return static_cast<Eigen::Index>(signal_names_.size()); }
  const std::vector<std::string>& state_names() const { return state_names_; }
  const std::vector<std::string>& signal_names() const { return signal_names_; }

  /// The per-joint series of the CSV form, in its order: each is a column per joint, named by
  /// the series and the joint from 1 (q1, q2, ...). u is the applied torque, u_cmd the
  /// commanded one.
  static constexpr const char* kJointSeries[] = {"q", "dq", "qd", "dqd", "e", "u", "u_cmd"};

  /// The CSV form's columns by series, in order: "t", each of kJointSeries, "states" (the
  /// controller's state names) and "signals" (its signal names). Readers find their columns by
  /// these names (the Python module does), never by position.
  static std::vector<std::pair<std::string, std::vector<std::string>>> csv_column_groups(
      Eigen::Index dof, const std::vector<std::string>& state_names,
      const std::vector<std::string>& signal_names);

  /// Column names of the CSV form: the groups of csv_column_groups, one after another.
  std::vector<std::string> csv_columns() const;
  /// Appends the CSV form to `out`: the header, then one row per sample in csv_columns() order.
  /// `out` is reserved once to csv_size_bound() more bytes, so it never reallocates meanwhile.
  void append_csv(std::string& out) const;
  /// An upper bound of the CSV form's size in bytes.
  std::size_t csv_size_bound() const;

 private:
  ConstView view(const std::vector<double>& data, Eigen::Index columns) const {
    return ConstView(data.data(), static_cast<Eigen::Index>(size()), columns);
  }

  Eigen::Index dof_;
  std::vector<std::string> state_names_;
  std::vector<std::string> signal_names_;
  std::vector<double> time_, q_, dq_, qd_, dqd_, u_, u_cmd_, state_, signals_;
};

}  // namespace ctrlbench
