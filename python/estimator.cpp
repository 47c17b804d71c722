// hocbf.Estimator and hocbf.Sensors: the scenario's state estimator (EKF or
// UKF, estimator.type) as an object with predict/update for a user's own
// loop, and the scenario's simulated sensors that produce the measurements
// it takes. Both are the library's own (sensing::Estimator,
// sensing::SensorReadings): a loop of read/predict/update reproduces a run's
// estimate (docs/python.md, "Estimators").
#include "hocbf/sensing/estimator.hpp"

#include <pybind11/numpy.h>

#include <array>
#include <cmath>
#include <memory>

#include "array_arguments.hpp"
#include "bindings.hpp"
#include "constructed_only.hpp"
#include "hocbf/errors.hpp"
#include "hocbf/sensing/chi_squared.hpp"
#include "hocbf/sensing/sensor_readings.hpp"
#include "hocbf/systems/system_registry.hpp"
#include "scenario_handle.hpp"

namespace hocbf::python {
namespace {

using sensing::StateMatrix;

std::string names_of(const std::vector<model::VariableInfo>& vars) {
  std::string out;
  for (const auto& v : vars) out += (out.empty() ? "" : ", ") + v.name;
  return out;
}

template <class Vector>
py::array_t<double> vector_array(const Vector& v) {
  py::array_t<double> out(static_cast<py::ssize_t>(v.size()));
  std::copy_n(v.data(), v.size(), out.mutable_data());
  return out;
}

template <class Matrix>
py::array_t<double> matrix_array(const Matrix& a) {
  py::array_t<double> out({static_cast<py::ssize_t>(a.rows()), static_cast<py::ssize_t>(a.cols())});
  double* d = out.mutable_data();
  for (Eigen::Index i = 0; i < a.rows(); ++i)
    for (Eigen::Index j = 0; j < a.cols(); ++j) d[i * a.cols() + j] = a(i, j);
  return out;
}

void require_finite(const Doubles& a, const char* name) {
  for (py::ssize_t i = 0; i < a.size(); ++i) {
    if (!std::isfinite(a.data()[i])) {
      throw py::value_error(std::string(name) + ": element " + std::to_string(i) + " is " +
                            std::to_string(a.data()[i]) + ", expected finite numbers");
    }
  }
}

int checked_step(int step) {
  if (step < 0) throw py::value_error("step: " + std::to_string(step) + ", expected >= 0");
  return step;
}

// What both objects hold: the scenario (which owns the system) and its
// measurement model, built once.
struct SensingParts {
  explicit SensingParts(Scenario s, const char* what) : scenario(std::move(s)) {
    const config::Scenario& c = scenario->loaded.scenario;
    if (c.estimator.type == sensing::EstimatorType::kNone) {
      throw py::value_error(std::string(what) + ": " + scenario->file +
                            " has estimator.type none (set estimator.type to ekf or ukf and "
                            "sensing.measurements; docs/estimation.md)");
    }
    measurements = std::make_unique<sensing::MeasurementModel>(c.sensing.measurements,
                                                               c.system_model().state_dim());
  }
  const config::Scenario& config() const { return scenario->loaded.scenario; }
  int state_dim() const { return config().system_model().state_dim(); }
  int measurement_dim(int step) const { return measurements->due_dim(checked_step(step)); }

  Scenario scenario;
  std::unique_ptr<sensing::MeasurementModel> measurements;
};

class PyEstimator {
 public:
  explicit PyEstimator(Scenario scenario) : parts_(std::move(scenario), "hocbf.Estimator") {
    const config::Scenario& c = parts_.config();
    n_ = parts_.state_dim();
    m_ = c.system_model().input_dim();
    estimator_ = sensing::make_estimator(c.system_model(), *parts_.measurements, c.estimator);
    for (int d = 1; d <= sensing::kMaxMeasurementDim; ++d) {
      thresholds_[static_cast<std::size_t>(d)] =
          sensing::chi_squared_quantile(1.0 - c.estimator.false_alarm_rate, d);
    }
    reset_to_prior();
  }

  void reset(const py::object& mean, const py::object& covariance) {
    if (mean.is_none() != covariance.is_none()) {
      throw py::value_error(
          "reset: give both mean and covariance, or neither (the scenario's prior)");
    }
    if (mean.is_none()) {
      reset_to_prior();
      return;
    }
    const std::string vec = "(" + std::to_string(n_) + ",)";
    const std::string mat = "(" + std::to_string(n_) + ", " + std::to_string(n_) + ")";
    const Doubles x = numbers(mean, "mean", 1, n_, vec, states());
    const Doubles p = numbers(covariance, "covariance", 2, n_, mat, states());
    if (p.shape(0) != n_) {
      throw py::value_error("covariance: shape " + shape_text(p) + ", expected " + mat + " (" +
                            states() + ")");
    }
    require_finite(x, "mean");
    require_finite(p, "covariance");
    StateVector x0(n_);
    StateMatrix p0(n_, n_);
    std::copy_n(x.data(), n_, x0.data());
    double largest = 0.0;
    for (int i = 0; i < n_; ++i)
      for (int j = 0; j < n_; ++j) {
        p0(i, j) = p.data()[i * n_ + j];
        largest = std::max(largest, std::abs(p0(i, j)));
      }
    for (int i = 0; i < n_; ++i)
      for (int j = 0; j < i; ++j) {
        if (std::abs(p0(i, j) - p0(j, i)) > 1e-12 * largest) {
          throw py::value_error("covariance: not symmetric (element [" + std::to_string(i) + ", " +
                                std::to_string(j) + "] differs from [" + std::to_string(j) + ", " +
                                std::to_string(i) +
                                "]), expected a symmetric positive "
                                "definite matrix");
        }
      }
    if (Eigen::LLT<StateMatrix>(p0).info() != Eigen::Success) {
      throw py::value_error(
          "covariance: not positive definite (Cholesky failed), expected a symmetric positive "
          "definite matrix");
    }
    start(x0, p0);
  }

  void predict(const py::handle& u, double dt) {
    const Doubles a = numbers(u, "u", 1, m_, "(" + std::to_string(m_) + ",)", inputs());
    require_finite(a, "u");
    if (!(dt > 0.0) || !std::isfinite(dt)) {
      throw py::value_error("dt: " + std::to_string(dt) + ", expected a finite time > 0 (s)");
    }
    u_.resize(m_);
    std::copy_n(a.data(), m_, u_.data());
    const double t_end = time_ + dt;
    guarded([&] { estimator_->predict(u_, dt, t_end); });
    time_ = t_end;
  }

  void update(const py::handle& z, int step) {
    const int dim = parts_.measurement_dim(step);
    if (dim == 0) {
      throw py::value_error("step " + std::to_string(step) +
                            ": no measurement is due (sensing.measurements' every); call update "
                            "only when measurement_dim(step) > 0");
    }
    const Doubles a = numbers(z, "z", 1, dim, "(" + std::to_string(dim) + ",)",
                              "the measurements due at step " + std::to_string(step) +
                                  ", stacked in sensing.measurements' order");
    require_finite(a, "z");
    z_.resize(dim);
    std::copy_n(a.data(), dim, z_.data());
    sensing::MeasurementVector residual;
    double nis = 0.0;
    guarded([&] {
      estimator_->predict_measurement(step, time_);
      estimator_->residual(z_, residual);
      nis = estimator_->normalised_innovation_squared(residual);
      estimator_->update(residual, time_);
    });
    innovation_ = residual;
    predicted_ = estimator_->predicted_measurement();
    s_ = estimator_->innovation_covariance();
    nis_ = nis;
    dof_ = estimator_->degrees_of_freedom();  // less a skipped bearing (docs/estimation.md)
    alarm_ = dof_ > 0 && nis > threshold(dof_);
  }

  double threshold(int dof) const {
    if (dof < 1 || dof > sensing::kMaxMeasurementDim) {
      throw py::value_error("dof: " + std::to_string(dof) + ", expected 1.." +
                            std::to_string(sensing::kMaxMeasurementDim));
    }
    return thresholds_[static_cast<std::size_t>(dof)];
  }

  std::string type() const { return estimator_->name(); }
  int state_dim() const { return n_; }
  int input_dim() const { return m_; }
  int measurement_dim(int step) const { return parts_.measurement_dim(step); }
  double time() const { return time_; }
  double false_alarm_rate() const { return parts_.config().estimator.false_alarm_rate; }
  py::array_t<double> mean() const { return vector_array(estimator_->mean()); }
  py::array_t<double> covariance() const { return matrix_array(estimator_->covariance()); }
  py::array_t<double> innovation() const { return vector_array(innovation_); }
  py::array_t<double> predicted_measurement() const { return vector_array(predicted_); }
  py::array_t<double> innovation_covariance() const { return matrix_array(s_); }
  double nis() const { return nis_; }
  int dof() const { return dof_; }
  bool alarm() const { return alarm_; }
  const Scenario& scenario() const { return parts_.scenario; }
  std::string states() const { return names_of(parts_.config().system_model().states()); }
  std::string inputs() const { return names_of(parts_.config().system_model().inputs()); }

 private:
  void reset_to_prior() {
    const config::Scenario& c = parts_.config();
    const sensing::Prior prior = sensing::run_prior(c.estimator, c.initial_state, c.sensing.seed);
    start(prior.mean, prior.covariance);
  }

  void start(const StateVector& mean, const StateMatrix& covariance) {
    estimator_->reset(mean, covariance);
    time_ = 0.0;
    innovation_.resize(0);
    predicted_.resize(0);
    s_.resize(0, 0);
    nis_ = std::nan("");
    dof_ = 0;
    alarm_ = false;
  }

  // Runs STEP of the estimator; on a RuntimeFailure (the library's message:
  // the estimator, the stage, the time) the belief is put back as it was
  // before the call, and the failure becomes a RuntimeError.
  template <class Step>
  void guarded(Step step) {
    const StateVector mean = estimator_->mean();
    const StateMatrix covariance = estimator_->covariance();
    try {
      step();
    } catch (const RuntimeFailure&) {
      estimator_->reset(mean, covariance);
      throw;
    }
  }

  SensingParts parts_;
  int n_ = 0, m_ = 0;
  std::unique_ptr<sensing::Estimator> estimator_;
  std::array<double, sensing::kMaxMeasurementDim + 1> thresholds_{};
  double time_ = 0.0;
  InputVector u_;
  sensing::MeasurementVector z_, innovation_, predicted_;
  sensing::MeasurementMatrix s_;
  double nis_ = 0.0;
  int dof_ = 0;
  bool alarm_ = false;
};

class PySensors {
 public:
  explicit PySensors(Scenario scenario) : parts_(std::move(scenario), "hocbf.Sensors") {
    const config::Scenario& c = parts_.config();
    error_ = sensing::make_sensing_model(c.sensing, systems::scenario_barriers(c));
    readings_ =
        std::make_unique<sensing::SensorReadings>(*error_, *parts_.measurements, c.sensing.seed);
    reset();
  }

  void reset() {
    error_->reset();
    readings_->reset();
  }

  py::array_t<double> read(int step, const py::handle& x_true) {
    const int n = parts_.state_dim();
    const Doubles a = numbers(x_true, "x", 1, n, "(" + std::to_string(n) + ",)",
                              names_of(parts_.config().system_model().states()));
    require_finite(a, "x");
    StateVector x(n);
    std::copy_n(a.data(), n, x.data());
    readings_->read(checked_step(step), x, z_);
    return vector_array(z_);
  }

  int measurement_dim(int step) const { return parts_.measurement_dim(step); }
  const Scenario& scenario() const { return parts_.scenario; }

 private:
  SensingParts parts_;
  std::unique_ptr<sensing::SensingModel> error_;
  std::unique_ptr<sensing::SensorReadings> readings_;
  sensing::MeasurementVector z_;
};

}  // namespace
}  // namespace hocbf::python

HOCBF_PYTHON_CONSTRUCTED_ONLY(hocbf::python::PyEstimator, "hocbf.Estimator(scenario)");
HOCBF_PYTHON_CONSTRUCTED_ONLY(hocbf::python::PySensors, "hocbf.Sensors(scenario)");

namespace hocbf::python {

void bind_estimator(py::module_& m) {
  py::class_<PyEstimator>(
      m, "Estimator",
      "The scenario's state estimator (estimator.type ekf or ukf, with its sensing.measurements, "
      "process noise and detector) for your own loop: est.predict(u, dt) with the input applied "
      "over dt, est.update(z, step) with the measurements due at that control step, est.mean "
      "and est.covariance. Starts from the scenario's prior, as a run does. A numerical failure "
      "raises RuntimeError with the library's message and leaves the belief as it was "
      "(docs/python.md, \"Estimators\").")
      .def(py::init<Scenario>(), py::arg("scenario").none(false))
      .def("reset", &PyEstimator::reset, py::arg("mean") = py::none(),
           py::arg("covariance") = py::none(),
           "reset(): the scenario's prior (estimator.initial_mean, initial_std, and the draw of "
           "draw_initial_error from sensing.seed), exactly as a run starts; reset(mean, "
           "covariance): that belief (shape (n,) and (n, n), symmetric positive definite). "
           "Also sets time to 0 and forgets the last update.")
      .def("predict", &PyEstimator::predict, py::arg("u"), py::arg("dt"),
           "The belief dt seconds later, with u (shape (m,)) held over them (one RK4 step, + Q).")
      .def("update", &PyEstimator::update, py::arg("z"), py::arg("step"),
           "The correction by z (shape (measurement_dim(step),)): the readings of the "
           "measurements due at control step `step`, stacked in sensing.measurements' order. "
           "Sets innovation, nis, dof and alarm. ValueError when nothing is due at that step.")
      .def("measurement_dim", &PyEstimator::measurement_dim, py::arg("step"),
           "Components measured at control step `step` (0: nothing is due, only predict)")
      .def("threshold", &PyEstimator::threshold, py::arg("dof"),
           "The detector's chi-squared threshold for dof degrees of freedom "
           "(quantile of 1 - false_alarm_rate)")
      .def_property_readonly("type", &PyEstimator::type, "'ekf' or 'ukf'")
      .def_property_readonly("state_dim", &PyEstimator::state_dim)
      .def_property_readonly("input_dim", &PyEstimator::input_dim)
      .def_property_readonly("time", &PyEstimator::time, "s: the sum of the dt since reset")
      .def_property_readonly("false_alarm_rate", &PyEstimator::false_alarm_rate)
      .def_property_readonly("mean", &PyEstimator::mean, "The estimate, shape (n,) (a copy)")
      .def_property_readonly("covariance", &PyEstimator::covariance,
                             "Its covariance, shape (n, n) (a copy)")
      .def_property_readonly("innovation", &PyEstimator::innovation,
                             "Of the last update: z - predicted measurement (angles wrapped), "
                             "shape (dof,); shape (0,) before any update")
      .def_property_readonly("predicted_measurement", &PyEstimator::predicted_measurement,
                             "Of the last update, shape (dof,)")
      .def_property_readonly("innovation_covariance", &PyEstimator::innovation_covariance,
                             "S of the last update, shape (dof, dof)")
      .def_property_readonly("nis", &PyEstimator::nis,
                             "Of the last update: innovation^T S^-1 innovation (nan before any)")
      .def_property_readonly("dof", &PyEstimator::dof,
                             "Of the last update: its components (0 before any)")
      .def_property_readonly("alarm", &PyEstimator::alarm,
                             "Of the last update: nis > threshold(dof)")
      .def_property_readonly("scenario", &PyEstimator::scenario);

  py::class_<PySensors>(
      m, "Sensors",
      "The scenario's simulated sensors (sensing.measurements with the sensing.error model's "
      "error and Gaussian noise from sensing.seed), as a run reads them: z = s.read(step, x) at "
      "each control step from the true state x. Without the stealthy attacker's bias "
      "(sensing.attack needs the estimator: only a run adds it).")
      .def(py::init<Scenario>(), py::arg("scenario").none(false))
      .def("reset", &PySensors::reset, "Restarts the error model and the noise from the seed.")
      .def("read", &PySensors::read, py::arg("step"), py::arg("x"),
           "The readings of the measurements due at control step `step` from the true state x "
           "(shape (n,)): shape (measurement_dim(step),), empty when nothing is due (then "
           "nothing is drawn). Call it once per step, in order, as a run does.")
      .def("measurement_dim", &PySensors::measurement_dim, py::arg("step"))
      .def_property_readonly("scenario", &PySensors::scenario);
}

}  // namespace hocbf::python
