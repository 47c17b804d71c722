#include "hocbf/sensing/measurement_model.hpp"

#include <array>
#include <cmath>
#include <utility>

#include "hocbf/math/dual.hpp"

namespace hocbf::sensing {
namespace {

using D = math::Dual<double>;

// atan2 with its derivative: d atan2(y, x) = (x dy - y dx) / (x^2 + y^2).
double atan2_of(double y, double x) { return std::atan2(y, x); }
D atan2_of(const D& y, const D& x) {
  const double r_sq = x.v * x.v + y.v * y.v;
  // At the landmark itself the derivative is undefined; the estimators skip
  // that bearing (skip_mask), so any finite row does.
  if (!(r_sq > 0.0)) return {std::atan2(y.v, x.v), 0.0};
  return {std::atan2(y.v, x.v), (x.v * y.d - y.v * x.d) / r_sq};
}

// |(x, y)| with its derivative (x dx + y dy) / r, 0 at the origin (the cone's
// subgradient there, where sqrt's derivative would be 0 / 0).
double range_of(double x, double y) { return std::sqrt(x * x + y * y); }
D range_of(const D& x, const D& y) {
  const D r_sq = x * x + y * y;
  if (!(r_sq.v > 0.0)) return {0.0, 0.0};
  return sqrt(r_sq);
}

// One block's components at X (a double or a dual state) into OUT.
template <class S>
void evaluate_block(const MeasurementSpec& m, const S* x, S* out) {
  if (m.kind != MeasurementKind::kRangeBearing) {
    for (std::size_t j = 0; j < m.states.size(); ++j) out[j] = x[m.states[j]];
    return;
  }
  const S& px = x[m.states[0]];
  const S& py = x[m.states[1]];
  for (std::size_t l = 0; l < m.landmarks.size(); ++l) {
    const S dx = S(m.landmarks[l].x()) - px;
    const S dy = S(m.landmarks[l].y()) - py;
    out[2 * l] = range_of(dx, dy);
    S bearing = atan2_of(dy, dx);
    if (m.states[2] >= 0) bearing = bearing - x[m.states[2]];
    out[2 * l + 1] = bearing;
  }
}

}  // namespace

int measurement_dim(const MeasurementSpec& spec) {
  if (spec.kind == MeasurementKind::kRangeBearing) {
    return 2 * static_cast<int>(spec.landmarks.size());
  }
  return static_cast<int>(spec.states.size());
}

double wrap_angle(double a) {
  constexpr double kPi = 3.14159265358979323846;
  if (a > -kPi && a <= kPi) return a;
  a = std::fmod(a, 2.0 * kPi);  // exact
  if (a > kPi) a -= 2.0 * kPi;
  if (a <= -kPi) a += 2.0 * kPi;
  return a;
}

MeasurementModel::MeasurementModel(std::vector<MeasurementSpec> specs, int state_dim)
    : specs_(std::move(specs)), state_dim_(state_dim) {}

bool MeasurementModel::due(int i, int step) const { return step % block(i).every == 0; }

int MeasurementModel::due_dim(int step) const {
  int m = 0;
  for (int i = 0; i < block_count(); ++i) {
    if (due(i, step)) m += measurement_dim(block(i));
  }
  return m;
}

int MeasurementModel::offset(int i, int step) const {
  if (!due(i, step)) return -1;
  int m = 0;
  for (int j = 0; j < i; ++j) {
    if (due(j, step)) m += measurement_dim(block(j));
  }
  return m;
}

void MeasurementModel::evaluate(int step, const StateVector& x, MeasurementVector& z) const {
  z.resize(due_dim(step));
  int at = 0;
  for (int i = 0; i < block_count(); ++i) {
    if (!due(i, step)) continue;
    evaluate_block<double>(block(i), x.data(), z.data() + at);
    at += measurement_dim(block(i));
  }
}

void MeasurementModel::evaluate(int step, const StateVector& x, MeasurementVector& z,
                                MeasurementJacobian& h) const {
  evaluate(step, x, z);
  const int m = static_cast<int>(z.size());
  h.resize(m, state_dim_);
  // One dual pass a state: column c of H is d s / d x_c.
  std::array<D, kMaxStateDim> xd;
  std::array<D, kMaxMeasurementDim> out;
  for (int c = 0; c < state_dim_; ++c) {
    for (int i = 0; i < state_dim_; ++i)
      xd[static_cast<std::size_t>(i)] = D(x(i), i == c ? 1.0 : 0.0);
    int at = 0;
    for (int i = 0; i < block_count(); ++i) {
      if (!due(i, step)) continue;
      evaluate_block<D>(block(i), xd.data(), out.data() + at);
      at += measurement_dim(block(i));
    }
    for (int r = 0; r < m; ++r) h(r, c) = out[static_cast<std::size_t>(r)].d;
  }
}

void MeasurementModel::noise_std(int step, MeasurementVector& sd) const {
  sd.resize(due_dim(step));
  int at = 0;
  for (int i = 0; i < block_count(); ++i) {
    if (!due(i, step)) continue;
    const MeasurementSpec& b = block(i);
    const int n = measurement_dim(b);
    const int given = static_cast<int>(b.noise_std.size());
    for (int j = 0; j < n; ++j) sd(at + j) = b.noise_std[static_cast<std::size_t>(j % given)];
    at += n;
  }
}

void MeasurementModel::angle_mask(int step, MeasurementVector& mask) const {
  mask.resize(due_dim(step));
  int at = 0;
  for (int i = 0; i < block_count(); ++i) {
    if (!due(i, step)) continue;
    const MeasurementSpec& b = block(i);
    const int n = measurement_dim(b);
    for (int j = 0; j < n; ++j) {
      const bool angle = b.kind == MeasurementKind::kHeading ||
                         (b.kind == MeasurementKind::kRangeBearing && j % 2 == 1);
      mask(at + j) = angle ? 1.0 : 0.0;
    }
    at += n;
  }
}

int MeasurementModel::skip_mask(int step, const StateVector& x, MeasurementVector& mask) const {
  mask.setZero(due_dim(step));
  int at = 0, skipped = 0;
  for (int i = 0; i < block_count(); ++i) {
    if (!due(i, step)) continue;
    const MeasurementSpec& b = block(i);
    if (b.kind == MeasurementKind::kRangeBearing) {
      for (std::size_t l = 0; l < b.landmarks.size(); ++l) {
        const double d =
            std::hypot(b.landmarks[l].x() - x(b.states[0]), b.landmarks[l].y() - x(b.states[1]));
        if (!(d >= kBearingMinRange)) {
          mask(at + 2 * static_cast<int>(l) + 1) = 1.0;
          ++skipped;
        }
      }
    }
    at += measurement_dim(b);
  }
  return skipped;
}

}  // namespace hocbf::sensing
