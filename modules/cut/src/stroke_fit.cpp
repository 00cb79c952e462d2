// Stage 1: stroke fitting.
//
// Approximation: the polyline is resampled uniformly by arc length (mouse
// events arrive unevenly; uniform samples weight every part of the stroke
// alike), then fitted by a clamped cubic whose ends interpolate the stroke's
// ends, least squares for the inner control points (Piegl & Tiller 9.4.1).
// Knots are inserted one at a time in the span with the largest error until
// every sample is within the tolerance.
// Interpolation: Piegl & Tiller's global interpolation (9.2.1) with
// chord-length parameters and averaged knots.

#include "freecut/cut/stroke_fit.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "freecut/cut/assert.h"

namespace freecut {
namespace {

constexpr int kCubic = 3;

/// Consecutive points closer than this fraction of the polyline's length are
/// one point: below it chord-length parameters are indistinguishable from
/// rounding, and a repeated point would make the interpolation system singular.
constexpr double kCoincidentRelative = 1e-9;

/// Sample spacing is the tolerance: the fitted curve then stays within about
/// 1.5 tolerances of the stroke between samples too, and detail smaller than
/// the tolerance need not be resolved anyway.
constexpr double kSampleSpacingPerTolerance = 1.0;
/// Bounds on the sample count: enough to capture a stroke's shape even for a
/// huge tolerance, and few enough to keep a fit well under a millisecond
/// (a screen stroke is rarely longer than a couple of thousand pixels).
constexpr std::size_t kMinSamples = 32;
constexpr std::size_t kMaxSamples = 1024;

/// A span is split only if each half keeps at least this many samples: with
/// degree+1 samples per span the Schoenberg-Whitney condition holds, so the
/// least-squares normal equations stay positive definite.
constexpr std::size_t kMinSamplesPerSpan = kCubic + 1;

/// A new knot goes at the worst sample's parameter, but no closer to the
/// span's ends than this fraction of its width (a sliver span would hold too
/// few samples and make the fit oscillate).
constexpr double kKnotPlacementMargin = 0.25;

/// Cholesky pivots below this fraction of the largest diagonal entry count as
/// singular: about 1e4 ulps, far below any well-posed fit's conditioning.
constexpr double kSingularPivotRelative = 1e-12;
/// Membrane (first-difference) regularisation weight relative to the largest
/// diagonal entry, used only if the plain system is singular: small enough
/// not to move a well-determined fit measurably, large enough to pin down
/// control points no sample constrains (pulling them toward their neighbours,
/// which keeps the fit translation invariant, unlike a plain ridge term).
constexpr double kRegularisationRelative = 1e-9;

/// Foot-point projection of a sample onto the curve (Gauss-Newton): a few
/// steps suffice because it starts at the sample's own parameter, close to
/// the foot; it stops once the parameter moves less than ~100 ulps.
constexpr int kMaxProjectionSteps = 8;
constexpr double kProjectionParameterTolerance = 1e-14;

using Points = std::vector<glm::dvec3>;

Points withoutCoincidentPoints(const Points& points) {
    const double minDistance = kCoincidentRelative * polylineLength(points);
    Points kept{points.front()};
    for (std::size_t i = 1; i < points.size(); ++i) {
        if (glm::distance(kept.back(), points[i]) > minDistance) {
            kept.push_back(points[i]);
        }
    }
    // The stroke's last point is where the player let go: keep it exactly.
    if (kept.size() > 1 && glm::distance(kept.back(), points.back()) <= minDistance) {
        kept.back() = points.back();
    } else if (kept.size() == 1) {
        kept.push_back(points.back());
    }
    return kept;
}

std::size_t sampleIntervals(double length, double tolerance) {
    const double spacing = kSampleSpacingPerTolerance * tolerance;
    const double wanted = spacing > 0.0 ? std::ceil(length / spacing) : static_cast<double>(kMaxSamples);
    const double bounded = std::clamp(wanted, static_cast<double>(kMinSamples - 1), static_cast<double>(kMaxSamples - 1));
    return static_cast<std::size_t>(bounded);
}

/// Points at equal arc-length steps along the polyline, both ends included.
Points resampleByArcLength(const Points& points, double tolerance) {
    const double length = polylineLength(points);
    const std::size_t intervals = sampleIntervals(length, tolerance);
    Points samples{points.front()};
    samples.reserve(intervals + 1);
    std::size_t segment = 1;
    double segmentStart = 0.0;  // arc length at points[segment - 1]
    for (std::size_t k = 1; k < intervals; ++k) {
        const double target = length * static_cast<double>(k) / static_cast<double>(intervals);
        double segmentLength = glm::distance(points[segment - 1], points[segment]);
        while (segmentStart + segmentLength < target && segment + 1 < points.size()) {
            segmentStart += segmentLength;
            ++segment;
            segmentLength = glm::distance(points[segment - 1], points[segment]);
        }
        const double t = std::clamp((target - segmentStart) / segmentLength, 0.0, 1.0);
        samples.push_back(glm::mix(points[segment - 1], points[segment], t));
    }
    samples.push_back(points.back());
    return samples;
}

/// Chord-length parameters in [0, 1], exactly 0 and 1 at the ends.
std::vector<double> chordLengthParameters(const Points& points) {
    std::vector<double> parameters(points.size(), 0.0);
    for (std::size_t i = 1; i < points.size(); ++i) {
        parameters[i] = parameters[i - 1] + glm::distance(points[i - 1], points[i]);
    }
    const double total = parameters.back();
    for (double& t : parameters) {
        t /= total;
    }
    parameters.back() = 1.0;
    return parameters;
}

BSpline makeLine(const glm::dvec3& start, const glm::dvec3& end) {
    BSpline line;
    line.degree = 1;
    line.knots = {0.0, 0.0, 1.0, 1.0};
    line.control = {start, end};
    return line;
}

// ---------------------------------------------------------------------------
// Banded linear algebra. Both systems here are banded with half-bandwidth at
// most the degree; dense solves would cost O(n^3) for a 200-point stroke.

/// Symmetric positive definite band matrix, lower triangle stored by rows:
/// at(i, j) for i - bandwidth <= j <= i.
class SymmetricBandMatrix {
public:
    SymmetricBandMatrix(std::size_t size, std::size_t bandwidth)
        : size_(size), bandwidth_(bandwidth), values_(size * (bandwidth + 1), 0.0) {}

    double& at(std::size_t i, std::size_t j) { return values_[i * (bandwidth_ + 1) + (i - j)]; }
    [[nodiscard]] std::size_t size() const { return size_; }
    [[nodiscard]] std::size_t bandwidth() const { return bandwidth_; }

    [[nodiscard]] double maxDiagonal() const {
        double largest = 0.0;
        for (std::size_t i = 0; i < size_; ++i) {
            largest = std::max(largest, values_[i * (bandwidth_ + 1)]);
        }
        return largest;
    }

    /// In-place Cholesky factorisation A = L L^T. False if a pivot is at or
    /// below `pivotFloor` (numerically singular); the matrix is then spoilt.
    bool factorise(double pivotFloor) {
        for (std::size_t i = 0; i < size_; ++i) {
            const std::size_t first = i > bandwidth_ ? i - bandwidth_ : 0;
            for (std::size_t j = first; j <= i; ++j) {
                double sum = at(i, j);
                for (std::size_t k = first; k < j; ++k) {
                    sum -= at(i, k) * at(j, k);
                }
                if (j < i) {
                    at(i, j) = sum / at(j, j);
                } else if (sum > pivotFloor) {
                    at(i, i) = std::sqrt(sum);
                } else {
                    return false;
                }
            }
        }
        return true;
    }

    /// Solves L L^T x = b in place after factorise().
    void solve(Points& rhs) {
        for (std::size_t i = 0; i < size_; ++i) {
            const std::size_t first = i > bandwidth_ ? i - bandwidth_ : 0;
            for (std::size_t k = first; k < i; ++k) {
                rhs[i] -= at(i, k) * rhs[k];
            }
            rhs[i] /= at(i, i);
        }
        for (std::size_t i = size_; i-- > 0;) {
            const std::size_t last = std::min(size_ - 1, i + bandwidth_);
            for (std::size_t k = i + 1; k <= last; ++k) {
                rhs[i] -= at(k, i) * rhs[k];
            }
            rhs[i] /= at(i, i);
        }
    }

private:
    std::size_t size_;
    std::size_t bandwidth_;
    std::vector<double> values_;
};

/// General band matrix with `lower` sub- and `upper` super-diagonals, solved
/// by LU without pivoting: the B-spline collocation matrix is totally positive,
/// for which that is stable (de Boor & Pinkus 1977) and keeps the band.
class BandMatrix {
public:
    BandMatrix(std::size_t size, std::size_t lower, std::size_t upper)
        : size_(size), lower_(lower), upper_(upper), values_(size * (lower + upper + 1), 0.0) {}

    double& at(std::size_t i, std::size_t j) { return values_[i * (lower_ + upper_ + 1) + (j + lower_ - i)]; }

    /// Factorises and solves in place; false on a zero pivot (singular system).
    bool solve(Points& rhs) {
        for (std::size_t k = 0; k < size_; ++k) {
            const double pivot = at(k, k);
            if (!(std::abs(pivot) > 0.0)) {
                return false;
            }
            const std::size_t lastRow = std::min(size_ - 1, k + lower_);
            const std::size_t lastColumn = std::min(size_ - 1, k + upper_);
            for (std::size_t i = k + 1; i <= lastRow; ++i) {
                const double factor = at(i, k) / pivot;
                if (factor == 0.0) {
                    continue;
                }
                for (std::size_t j = k + 1; j <= lastColumn; ++j) {
                    at(i, j) -= factor * at(k, j);
                }
                rhs[i] -= factor * rhs[k];
            }
        }
        for (std::size_t i = size_; i-- > 0;) {
            const std::size_t lastColumn = std::min(size_ - 1, i + upper_);
            for (std::size_t j = i + 1; j <= lastColumn; ++j) {
                rhs[i] -= at(i, j) * rhs[j];
            }
            rhs[i] /= at(i, i);
        }
        return true;
    }

private:
    std::size_t size_;
    std::size_t lower_;
    std::size_t upper_;
    std::vector<double> values_;
};

// ---------------------------------------------------------------------------
// Global interpolation.

/// Knots by averaging (Piegl & Tiller eq. 9.8): every span then holds a
/// parameter, so the collocation matrix is non-singular (Schoenberg-Whitney).
std::vector<double> averagedKnots(const std::vector<double>& parameters, int degree) {
    const auto p = static_cast<std::size_t>(degree);
    const std::size_t n = parameters.size() - 1;
    std::vector<double> knots(p + 1, 0.0);
    for (std::size_t j = 1; j + p <= n; ++j) {
        double sum = 0.0;
        for (std::size_t i = j; i < j + p; ++i) {
            sum += parameters[i];
        }
        knots.push_back(sum / static_cast<double>(p));
    }
    knots.insert(knots.end(), p + 1, 1.0);
    return knots;
}

/// The interpolating curve, or an invalid (empty) one if the system is singular.
BSpline interpolateThrough(const Points& points) {
    const int degree = std::min(kCubic, static_cast<int>(points.size()) - 1);
    const std::vector<double> parameters = chordLengthParameters(points);
    BSpline curve;
    curve.degree = degree;
    curve.knots = averagedKnots(parameters, degree);

    const std::size_t count = points.size();
    const auto p = static_cast<std::size_t>(degree);
    BandMatrix matrix(count, p, p);
    for (std::size_t row = 0; row < count; ++row) {
        const std::size_t span = findKnotSpan(curve.knots, degree, parameters[row]);
        const std::array<double, 4> basis = basisFunctions(curve.knots, degree, span, parameters[row]);
        for (std::size_t j = 0; j <= p; ++j) {
            const std::size_t column = span - p + j;
            // Averaged knots put t_row inside the support of N_row, so every
            // non-zero of the row lies within `degree` of the diagonal.
            FREECUT_ASSERT(column + p >= row && column <= row + p, "collocation row outside its band");
            matrix.at(row, column) = basis[j];
        }
    }
    Points solution = points;
    if (!matrix.solve(solution)) {
        return {};
    }
    curve.control = std::move(solution);
    return curve;
}

// ---------------------------------------------------------------------------
// Least-squares approximation with knot insertion.

/// One sample's place in the current knot vector.
struct SampleBasis {
    std::size_t span = 0;
    std::array<double, 4> values{};
};

class ApproximationFit {
public:
    ApproximationFit(Points samples, double tolerance, int maxControlPoints)
        : samples_(std::move(samples)),
          parameters_(chordLengthParameters(samples_)),  // samples_ is declared first
          tolerance_(tolerance),
          maxControlPoints_(std::max(maxControlPoints, kCubic + 1)) {
        curve_.degree = kCubic;
        curve_.knots = {0.0, 0.0, 0.0, 0.0, 1.0, 1.0, 1.0, 1.0};
    }

    CurveFitResult run() {
        while (true) {
            computeBasis();
            solveControlPoints();
            const double maxError = measureErrors();
            const bool withinTolerance = maxError <= tolerance_;
            const bool atCap = static_cast<int>(curve_.control.size()) >= maxControlPoints_;
            if (withinTolerance || atCap || !insertKnotInWorstSpan()) {
                return {curve_, maxError, samples_};
            }
        }
    }

private:
    [[nodiscard]] std::size_t controlCount() const { return curve_.knots.size() - kCubic - 1; }

    void computeBasis() {
        basis_.resize(samples_.size());
        for (std::size_t k = 0; k < samples_.size(); ++k) {
            basis_[k].span = findKnotSpan(curve_.knots, kCubic, parameters_[k]);
            basis_[k].values = basisFunctions(curve_.knots, kCubic, basis_[k].span, parameters_[k]);
        }
    }

    /// Normal equations for the inner control points P_1..P_{n-1}; P_0 and
    /// P_n are the stroke's ends.
    void solveControlPoints() {
        const std::size_t n = controlCount() - 1;
        const glm::dvec3 first = samples_.front();
        const glm::dvec3 last = samples_.back();
        const std::size_t unknowns = n - 1;
        SymmetricBandMatrix normal(unknowns, kCubic);
        Points rhs(unknowns, glm::dvec3(0.0));
        for (std::size_t k = 1; k + 1 < samples_.size(); ++k) {
            const SampleBasis& b = basis_[k];
            glm::dvec3 residual = samples_[k];
            for (std::size_t j = 0; j <= kCubic; ++j) {
                const std::size_t index = b.span - kCubic + j;
                if (index == 0) {
                    residual -= b.values[j] * first;
                } else if (index == n) {
                    residual -= b.values[j] * last;
                }
            }
            for (std::size_t j = 0; j <= kCubic; ++j) {
                const std::size_t row = b.span - kCubic + j;
                if (row == 0 || row == n) {
                    continue;
                }
                rhs[row - 1] += b.values[j] * residual;
                for (std::size_t i = 0; i <= j; ++i) {
                    const std::size_t column = b.span - kCubic + i;
                    if (column != 0) {
                        normal.at(row - 1, column - 1) += b.values[j] * b.values[i];
                    }
                }
            }
        }
        solveRobustly(normal, rhs, first, last);
        curve_.control.assign(n + 1, first);
        std::copy(rhs.begin(), rhs.end(), curve_.control.begin() + 1);
        curve_.control.back() = last;
    }

    static void solveRobustly(SymmetricBandMatrix& normal, Points& rhs, const glm::dvec3& first,
                              const glm::dvec3& last) {
        const double scale = normal.maxDiagonal();
        SymmetricBandMatrix backup = normal;
        if (scale > 0.0 && normal.factorise(kSingularPivotRelative * scale)) {
            normal.solve(rhs);
            return;
        }
        // Singular (some control point unconstrained): add the membrane term
        // lambda * sum |P_{i+1} - P_i|^2 over all control points, ends included.
        const double lambda = kRegularisationRelative * std::max(scale, 1.0);
        const std::size_t size = backup.size();
        for (std::size_t i = 0; i < size; ++i) {
            backup.at(i, i) += 2.0 * lambda;
            if (i > 0) {
                backup.at(i, i - 1) -= lambda;
            }
        }
        rhs.front() += lambda * first;
        rhs.back() += lambda * last;
        const bool factorised = backup.factorise(0.0);
        FREECUT_ASSERT(factorised, "membrane-regularised normal equations are positive definite");
        backup.solve(rhs);
    }

    /// Distance of a sample to the curve: from its own parameter, refined to
    /// the foot point when that parameter's point is not within tolerance.
    [[nodiscard]] double sampleError(std::size_t k) const {
        const SampleBasis& b = basis_[k];
        glm::dvec3 point(0.0);
        for (std::size_t j = 0; j <= kCubic; ++j) {
            point += b.values[j] * curve_.control[b.span - kCubic + j];
        }
        const double direct = glm::distance(point, samples_[k]);
        return direct <= tolerance_ ? direct : std::min(direct, footPointDistance(k));
    }

    [[nodiscard]] double footPointDistance(std::size_t k) const {
        const glm::dvec3& sample = samples_[k];
        double t = parameters_[k];
        double best = std::numeric_limits<double>::infinity();
        for (int step = 0; step < kMaxProjectionSteps; ++step) {
            const glm::dvec3 offset = evaluate(curve_, t) - sample;
            best = std::min(best, glm::length(offset));
            const glm::dvec3 tangent = derivative(curve_, t);
            const double speed2 = glm::dot(tangent, tangent);
            if (!(speed2 > 0.0)) {
                break;
            }
            const double next = std::clamp(t - glm::dot(offset, tangent) / speed2, 0.0, 1.0);
            if (std::abs(next - t) < kProjectionParameterTolerance) {
                break;
            }
            t = next;
        }
        return std::min(best, glm::distance(evaluate(curve_, t), sample));
    }

    /// Per-span maximum error and the parameter of its worst sample.
    double measureErrors() {
        const std::size_t spans = controlCount() - kCubic;
        spanError_.assign(spans, -1.0);
        spanWorstParameter_.assign(spans, 0.0);
        double maxError = 0.0;
        for (std::size_t k = 0; k < samples_.size(); ++k) {
            const double error = sampleError(k);
            const std::size_t span = basis_[k].span - kCubic;
            if (error > spanError_[span]) {
                spanError_[span] = error;
                spanWorstParameter_[span] = parameters_[k];
            }
            maxError = std::max(maxError, error);
        }
        return maxError;
    }

    [[nodiscard]] std::size_t samplesIn(double from, double to) const {
        const auto lo = std::lower_bound(parameters_.begin(), parameters_.end(), from);
        const auto hi = std::lower_bound(parameters_.begin(), parameters_.end(), to);
        return static_cast<std::size_t>(hi - lo);
    }

    /// A knot inside span [u0, u1] that leaves enough samples on both sides:
    /// the worst sample's parameter (kept off the span's ends), else the middle.
    [[nodiscard]] bool splitPoint(double u0, double u1, double worst, double& knot) const {
        const double margin = kKnotPlacementMargin * (u1 - u0);
        for (const double candidate : {std::clamp(worst, u0 + margin, u1 - margin), 0.5 * (u0 + u1)}) {
            if (samplesIn(u0, candidate) >= kMinSamplesPerSpan && samplesIn(candidate, u1) >= kMinSamplesPerSpan) {
                knot = candidate;
                return true;
            }
        }
        return false;
    }

    /// Inserts one knot in the splittable span with the largest error above
    /// tolerance; false when no such span is left.
    bool insertKnotInWorstSpan() {
        std::vector<std::size_t> order(spanError_.size());
        for (std::size_t i = 0; i < order.size(); ++i) {
            order[i] = i;
        }
        std::sort(order.begin(), order.end(),
                  [&](std::size_t a, std::size_t b) { return spanError_[a] > spanError_[b]; });
        for (const std::size_t span : order) {
            if (spanError_[span] <= tolerance_) {
                return false;
            }
            const double u0 = curve_.knots[span + kCubic];
            const double u1 = curve_.knots[span + kCubic + 1];
            double knot = 0.0;
            if (splitPoint(u0, u1, spanWorstParameter_[span], knot)) {
                curve_.knots.insert(curve_.knots.begin() + static_cast<std::ptrdiff_t>(span + kCubic + 1), knot);
                return true;
            }
        }
        return false;
    }

    Points samples_;
    std::vector<double> parameters_;
    double tolerance_;
    int maxControlPoints_;
    BSpline curve_;
    std::vector<SampleBasis> basis_;
    std::vector<double> spanError_;
    std::vector<double> spanWorstParameter_;
};

bool allFinite(const Points& points) {
    return std::all_of(points.begin(), points.end(), [](const glm::dvec3& p) {
        return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
    });
}

double maxInterpolationError(const BSpline& curve, const Points& points) {
    const std::vector<double> parameters = chordLengthParameters(points);
    double maxError = 0.0;
    for (std::size_t k = 0; k < points.size(); ++k) {
        maxError = std::max(maxError, glm::distance(evaluate(curve, parameters[k]), points[k]));
    }
    return maxError;
}

}  // namespace

double polylineLength(const std::vector<glm::dvec3>& points) {
    double length = 0.0;
    for (std::size_t i = 1; i < points.size(); ++i) {
        length += glm::distance(points[i - 1], points[i]);
    }
    return length;
}

CurveFitResult fitCubicBSpline(const std::vector<glm::dvec3>& points, double tolerance, bool interpolate,
                               const FitOptions& options) {
    FREECUT_ASSERT(points.size() >= 2 && allFinite(points), "fitting needs >= 2 finite points");
    FREECUT_ASSERT(polylineLength(points) > 0.0, "fitting needs points that are not all equal");
    const Points distinct = withoutCoincidentPoints(points);
    if (distinct.size() == 2) {
        return {makeLine(distinct.front(), distinct.back()), 0.0, distinct};
    }
    if (interpolate) {
        BSpline curve = interpolateThrough(distinct);
        if (isValid(curve)) {
            const double error = maxInterpolationError(curve, distinct);
            return {std::move(curve), error, distinct};
        }
        // Only reachable through rounding in a pathological system: an
        // approximation at the tolerance is the closest safe answer.
    }
    return ApproximationFit(resampleByArcLength(distinct, tolerance), std::max(tolerance, 0.0), options.maxControlPoints).run();
}

}  // namespace freecut
