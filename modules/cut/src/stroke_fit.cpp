// Stage 1: stroke fitting.
//
// Approximation: the polyline is resampled uniformly by arc length (mouse
// events arrive unevenly; uniform samples weight every part of the stroke
// alike), then fitted by a clamped cubic whose ends interpolate the stroke's
// ends, least squares for the inner control points (Piegl & Tiller 9.4.1).
// Starting from one span, knots are inserted where the error is largest until
// every sample is within the tolerance: first on a coarse subset of the
// samples one knot per pass, then on all of them one knot per failing span
// per pass. Each pass moves the parameters of samples off the curve toward
// their foot points, so the fit minimises distances, not parametric slip.
// Interpolation: Piegl & Tiller's global interpolation (9.2.1) with
// chord-length parameters and averaged knots.

#include "freecut/cut/stroke_fit.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <utility>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "freecut/cut/assert.h"
#include "freecut/cut/tolerances.h"
#include "polyline_crossings.h"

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
/// Bounds on the number of sample intervals: enough to capture a stroke's
/// shape even for a huge tolerance, and few enough to keep a fit well under a
/// millisecond (a screen stroke is rarely longer than a couple of thousand pixels).
constexpr std::size_t kMinSampleIntervals = 32;
constexpr std::size_t kMaxSampleIntervals = 1024;
/// Knots are found on every m-th sample first, at most this many intervals,
/// then refined on all samples. A pass costs a solve and an error sweep over
/// the samples, and single knot insertion needs about one pass per knot, so
/// the coarse stage finds most knots at a fraction of the cost; the fine
/// stage usually needs only a few passes.
constexpr std::size_t kCoarseSampleIntervals = 128;

/// A span is split only if each half keeps at least this many samples. One
/// per span already satisfies the Schoenberg-Whitney condition for the inner
/// control points (every window of spans holds at least as many samples as
/// basis functions live inside it), so the normal equations stay positive
/// definite; two leave a margin against samples whose parameters move. Any
/// more would stop the knots from clustering at a sharp corner, which a
/// smooth cubic can only follow with very short spans.
constexpr std::size_t kMinSamplesPerSpan = 2;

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
/// the foot. It stops once a step moves the curve point by less than this
/// fraction of the tolerance: the distance is then stationary to second
/// order, so its remaining error is far below the tolerance.
constexpr int kMaxProjectionSteps = 4;
constexpr double kProjectionStepPerTolerance = 1e-3;
/// Only samples whose distance at their own parameter is within this many
/// tolerances get the exact foot-point search; for those further away the
/// fit is not close yet and one cheap parameter step suffices (the next
/// pass continues it). This keeps a pass's cost near one evaluation per sample.
constexpr double kFootPointRangePerTolerance = 1.5;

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

/// How the stroke is sampled: `intervals` equal arc-length steps, of which
/// every `coarseStride`-th sample forms the coarse set.
struct SamplingPlan {
    std::size_t intervals = 0;
    std::size_t coarseStride = 1;
};

SamplingPlan planSampling(double length, double tolerance) {
    const double spacing = kSampleSpacingPerTolerance * tolerance;
    const double wanted = spacing > 0.0 ? std::ceil(length / spacing) : static_cast<double>(kMaxSampleIntervals);
    const auto intervals = static_cast<std::size_t>(
        std::clamp(wanted, static_cast<double>(kMinSampleIntervals), static_cast<double>(kMaxSampleIntervals)));
    SamplingPlan plan;
    plan.coarseStride = (intervals + kCoarseSampleIntervals - 1) / kCoarseSampleIntervals;
    // Round up so that the coarse samples are exactly every stride-th sample.
    plan.intervals = (intervals + plan.coarseStride - 1) / plan.coarseStride * plan.coarseStride;
    return plan;
}

/// Points at equal arc-length steps along the polyline, both ends included.
Points resampleByArcLength(const Points& points, std::size_t intervals) {
    const double length = polylineLength(points);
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

/// How many knots a pass inserts. One, in the worst span, gives the fewest
/// knots but needs a solve and an error sweep per knot: right for the coarse
/// stage, which starts from a single span. The fine stage starts near the
/// tolerance and its failing spans are independent local defects (detail
/// the coarse samples missed), so one knot in each per pass converges in a
/// few passes with nearly the same knot count.
enum class KnotInsertion { WorstSpan, EveryFailingSpan };

/// One sample's place in the current knot vector.
struct SampleBasis {
    std::size_t span = 0;
    std::array<double, 4> values{};
};

struct PointAndTangent {
    glm::dvec3 point{0.0};
    glm::dvec3 tangent{0.0};
};

/// C(t) and C'(t) of a cubic from one span search: the tangent uses the
/// degree-2 basis on the same span with the derivative's control points
/// Q_i = 3 (P_{i+1} - P_i) / (u_{i+4} - u_{i+1}). The foot-point search calls
/// this for hundreds of samples per pass, so it avoids two de Boor runs.
PointAndTangent evaluateWithTangent(const BSpline& cubic, double t) {
    const std::size_t span = findKnotSpan(cubic.knots, kCubic, t);
    const std::array<double, 4> cubicBasis = basisFunctions(cubic.knots, kCubic, span, t);
    const std::array<double, 4> quadraticBasis = basisFunctions(cubic.knots, kCubic - 1, span, t);
    PointAndTangent result;
    for (std::size_t j = 0; j <= kCubic; ++j) {
        result.point += cubicBasis[j] * cubic.control[span - kCubic + j];
    }
    for (std::size_t j = 0; j < kCubic; ++j) {
        const std::size_t i = span - kCubic + j;
        const double width = cubic.knots[i + kCubic + 1] - cubic.knots[i + 1];
        result.tangent += quadraticBasis[j] * (static_cast<double>(kCubic) / width) *
                          (cubic.control[i + 1] - cubic.control[i]);
    }
    return result;
}

class ApproximationFit {
public:
    /// Starts from the given sample parameters (increasing, 0 and 1 at the
    /// ends) and clamped cubic knot vector on [0, 1].
    ApproximationFit(Points samples, std::vector<double> parameters, std::vector<double> knots, double tolerance,
                     std::size_t maxControlPoints, KnotInsertion insertion)
        : samples_(std::move(samples)),
          parameters_(std::move(parameters)),
          tolerance_(tolerance),
          insertion_(insertion),
          maxControlPoints_(std::max(maxControlPoints, static_cast<std::size_t>(kCubic + 1))),
          basis_(samples_.size()),
          basisCurrent_(samples_.size(), false) {
        curve_.degree = kCubic;
        curve_.knots = std::move(knots);
    }

    /// The sample parameters after parameter correction.
    [[nodiscard]] const std::vector<double>& parameters() const { return parameters_; }
    [[nodiscard]] std::vector<double> releaseParameters() { return std::move(parameters_); }
    /// After run(): the sample farthest from the curve, and whether the
    /// control point cap stopped the fit.
    [[nodiscard]] std::size_t worstSample() const { return worstSample_; }
    [[nodiscard]] bool atCap() const { return curve_.control.size() >= maxControlPoints_; }

    CurveFitResult run() {
        while (true) {
            updateBasis();
            solveControlPoints();
            const double maxError = measureErrors();
            const bool withinTolerance = maxError <= tolerance_;
            const bool atCap = curve_.control.size() >= maxControlPoints_;
            if (withinTolerance || atCap || !insertKnots()) {
                return {curve_, maxError, samples_};
            }
        }
    }

private:
    [[nodiscard]] std::size_t controlCount() const { return curve_.knots.size() - kCubic - 1; }
    [[nodiscard]] std::size_t spanCount() const { return controlCount() - kCubic; }
    [[nodiscard]] double spanStart(std::size_t span) const { return curve_.knots[span + kCubic]; }
    [[nodiscard]] double spanEnd(std::size_t span) const { return curve_.knots[span + kCubic + 1]; }

    /// Recomputes the basis of samples whose parameter or local knots changed
    /// since the last pass; the others keep theirs (a pass is then dominated
    /// by the solve and the error sweep, not by basis evaluation).
    void updateBasis() {
        for (std::size_t k = 0; k < samples_.size(); ++k) {
            if (!basisCurrent_[k]) {
                basis_[k].span = findKnotSpan(curve_.knots, kCubic, parameters_[k]);
                basis_[k].values = basisFunctions(curve_.knots, kCubic, basis_[k].span, parameters_[k]);
                basisCurrent_[k] = true;
            }
        }
    }

    /// Least squares for the inner control points P_1..P_{n-1}, the ends P_0
    /// and P_n being the stroke's ends. The Gram matrix is accumulated over
    /// all n+1 basis functions (no branches in the loop), then the end
    /// columns move to the right-hand side.
    void solveControlPoints() {
        const std::size_t n = controlCount() - 1;
        SymmetricBandMatrix gram(n + 1, kCubic);
        Points moments(n + 1, glm::dvec3(0.0));
        for (std::size_t k = 1; k + 1 < samples_.size(); ++k) {
            const SampleBasis& b = basis_[k];
            const std::size_t first = b.span - kCubic;
            for (std::size_t j = 0; j <= kCubic; ++j) {
                moments[first + j] += b.values[j] * samples_[k];
                for (std::size_t i = 0; i <= j; ++i) {
                    gram.at(first + j, first + i) += b.values[j] * b.values[i];
                }
            }
        }
        const glm::dvec3 start = samples_.front();
        const glm::dvec3 end = samples_.back();
        SymmetricBandMatrix normal(n - 1, kCubic);
        Points rhs(n - 1);
        for (std::size_t row = 1; row < n; ++row) {
            for (std::size_t column = row > kCubic ? row - kCubic : 1; column <= row; ++column) {
                normal.at(row - 1, column - 1) = gram.at(row, column);
            }
            rhs[row - 1] = moments[row];
            if (row <= kCubic) {
                rhs[row - 1] -= gram.at(row, 0) * start;
            }
            if (n - row <= kCubic) {
                rhs[row - 1] -= gram.at(n, row) * end;
            }
        }
        solveRobustly(normal, rhs, start, end);
        curve_.control.assign(n + 1, start);
        std::copy(rhs.begin(), rhs.end(), curve_.control.begin() + 1);
        curve_.control.back() = end;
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
        for (std::size_t i = 0; i < backup.size(); ++i) {
            backup.at(i, i) += 2.0 * lambda;
            if (i > 0) {
                backup.at(i, i - 1) -= lambda;
            }
        }
        rhs.front() += lambda * first;
        rhs.back() += lambda * last;
        [[maybe_unused]] const bool factorised = backup.factorise(0.0);
        FREECUT_ASSERT(factorised, "membrane-regularised normal equations are positive definite");
        backup.solve(rhs);
    }

    struct ParameterStep {
        double parameter = 0.0;
        double moved = 0.0;  ///< how far the curve point moves, to first order
    };

    /// One Gauss-Newton step of sample k's parameter toward its foot point.
    [[nodiscard]] ParameterStep parameterStep(std::size_t k, double t) const {
        const PointAndTangent at = evaluateWithTangent(curve_, t);
        const double speed2 = glm::dot(at.tangent, at.tangent);
        if (!(speed2 > 0.0)) {
            return {t, 0.0};
        }
        const double next = std::clamp(t - glm::dot(at.point - samples_[k], at.tangent) / speed2, 0.0, 1.0);
        return {next, std::abs(next - t) * std::sqrt(speed2)};
    }

    struct FootPoint {
        double distance = 0.0;
        double parameter = 0.0;
    };

    /// The nearest curve point to sample k around its parameter, or the best
    /// point seen. It stops as soon as the sample is certified within
    /// tolerance: a nearer point changes nothing.
    [[nodiscard]] FootPoint footPoint(std::size_t k, double directDistance) const {
        FootPoint best{directDistance, parameters_[k]};
        double t = parameters_[k];
        for (int step = 0; step < kMaxProjectionSteps && best.distance > tolerance_; ++step) {
            const ParameterStep next = parameterStep(k, t);
            t = next.parameter;
            if (const double distance = glm::distance(evaluate(curve_, t), samples_[k]); distance < best.distance) {
                best = {distance, t};
            }
            if (next.moved < kProjectionStepPerTolerance * tolerance_) {
                break;
            }
        }
        return best;
    }

    /// An upper bound on sample k's distance to the curve. When the point at
    /// the sample's own parameter is not within tolerance, the parameter moves
    /// toward the foot point (parameter correction, Hoschek 1988): the next
    /// least-squares solve then weighs the distance across the curve rather
    /// than the slip along it, which needs far fewer knots.
    double sampleError(std::size_t k) {
        const SampleBasis& b = basis_[k];
        glm::dvec3 point(0.0);
        for (std::size_t j = 0; j <= kCubic; ++j) {
            point += b.values[j] * curve_.control[b.span - kCubic + j];
        }
        const double direct = glm::distance(point, samples_[k]);
        if (direct <= tolerance_ || k == 0 || k + 1 == samples_.size()) {
            return direct;  // the ends are interpolated: their error is rounding
        }
        double error = direct;
        double corrected = parameters_[k];
        if (direct <= kFootPointRangePerTolerance * tolerance_) {
            const FootPoint foot = footPoint(k, direct);
            error = foot.distance;
            corrected = foot.parameter;
        } else {
            corrected = parameterStep(k, parameters_[k]).parameter;
        }
        // Parameters must stay in stroke order, strictly: a step may take at
        // most half the gap to a neighbour, so samples whose foot lies past
        // the curve's end cannot pile up on it (they would then hold a span
        // open that no knot can split).
        const double lowest = 0.5 * (parameters_[k - 1] + parameters_[k]);
        const double highest = 0.5 * (parameters_[k] + parameters_[k + 1]);
        parameters_[k] = std::clamp(corrected, lowest, highest);
        basisCurrent_[k] = false;
        return error;
    }

    /// Per-span maximum error and the parameter of its worst sample.
    double measureErrors() {
        spanError_.assign(spanCount(), -1.0);
        spanWorstParameter_.assign(spanCount(), 0.0);
        double maxError = 0.0;
        for (std::size_t k = 0; k < samples_.size(); ++k) {
            const std::size_t span = basis_[k].span - kCubic;
            const double error = sampleError(k);
            if (error > spanError_[span]) {
                spanError_[span] = error;
                spanWorstParameter_[span] = parameters_[k];
            }
            if (error > maxError) {
                maxError = error;
                worstSample_ = k;
            }
        }
        return maxError;
    }

    /// Samples with parameters in [from, to), or [from, 1] for the last span.
    [[nodiscard]] std::size_t samplesIn(double from, double to) const {
        const auto lo = std::lower_bound(parameters_.begin(), parameters_.end(), from);
        const auto hi = to >= 1.0 ? parameters_.end() : std::lower_bound(parameters_.begin(), parameters_.end(), to);
        return static_cast<std::size_t>(hi - lo);
    }

    /// A knot inside the span that leaves enough samples on both sides: near
    /// `worst` (kept within the span's middle part), else the middle; none if
    /// the span is too short.
    [[nodiscard]] std::optional<double> splitPoint(std::size_t span, double worst) const {
        const double u0 = spanStart(span);
        const double u1 = spanEnd(span);
        const double margin = kKnotPlacementMargin * (u1 - u0);
        for (const double candidate : {std::clamp(worst, u0 + margin, u1 - margin), 0.5 * (u0 + u1)}) {
            if (samplesIn(u0, candidate) >= kMinSamplesPerSpan && samplesIn(candidate, u1) >= kMinSamplesPerSpan) {
                return candidate;
            }
        }
        return std::nullopt;
    }

    /// The span, then its neighbours, wider first. A span too short to split
    /// gets help from a neighbour: the basis functions over a span reach into
    /// its neighbours, so a knot there frees the fit too.
    [[nodiscard]] std::vector<std::size_t> spanAndNeighbours(std::size_t span) const {
        std::vector<std::size_t> candidates{span};
        if (span > 0) {
            candidates.push_back(span - 1);
        }
        if (span + 1 < spanCount()) {
            candidates.push_back(span + 1);
        }
        const auto width = [&](std::size_t i) { return spanEnd(i) - spanStart(i); };
        if (candidates.size() == 3 && width(candidates[2]) > width(candidates[1])) {
            std::swap(candidates[1], candidates[2]);
        }
        return candidates;
    }

    /// Knot insertion, worst span first: a failing span gets a knot, or if it
    /// is too short, a neighbour does; WorstSpan stops after one knot,
    /// EveryFailingSpan gives every failing span one (up to the cap). False
    /// when nothing above tolerance can be split.
    bool insertKnots() {
        std::vector<std::size_t> order(spanCount());
        for (std::size_t i = 0; i < order.size(); ++i) {
            order[i] = i;
        }
        std::sort(order.begin(), order.end(),
                  [&](std::size_t a, std::size_t b) { return spanError_[a] > spanError_[b]; });
        std::vector<std::pair<std::size_t, double>> splits;  // (span, knot)
        std::vector<bool> splitThisPass(spanCount(), false);
        for (const std::size_t span : order) {
            const bool enough = insertion_ == KnotInsertion::WorstSpan && !splits.empty();
            if (spanError_[span] <= tolerance_ || enough || controlCount() + splits.size() >= maxControlPoints_) {
                break;
            }
            for (const std::size_t candidate : spanAndNeighbours(span)) {
                if (splitThisPass[candidate]) {
                    break;  // this region is refined in this pass already
                }
                if (const std::optional<double> knot = splitPoint(candidate, spanWorstParameter_[span])) {
                    splits.emplace_back(candidate, *knot);
                    splitThisPass[candidate] = true;
                    break;
                }
            }
        }
        // Right to left, so that the span indices still to insert stay valid.
        std::sort(splits.begin(), splits.end());
        for (auto split = splits.rbegin(); split != splits.rend(); ++split) {
            insertKnot(split->first, split->second);
        }
        return !splits.empty();
    }

    /// A knot in span s changes only the basis functions whose knot sequence
    /// now contains it, N_{s-3..s} (knot indices), which live on the old
    /// knots [u_{s-3}, u_{s+4}]: samples there need a new basis, samples
    /// after it keep their values with the span index moved by one.
    void insertKnot(std::size_t span, double knot) {
        const std::size_t s = span + kCubic;  // knot index of the span's start
        const double affectedFrom = curve_.knots[s - kCubic];
        const double affectedTo = curve_.knots[std::min(s + kCubic + 1, curve_.knots.size() - 1)];
        curve_.knots.insert(curve_.knots.begin() + static_cast<std::ptrdiff_t>(s + 1), knot);
        for (std::size_t k = 0; k < samples_.size(); ++k) {
            const double t = parameters_[k];
            if (t >= affectedFrom && t <= affectedTo) {
                basisCurrent_[k] = false;
            } else if (t > affectedTo) {
                ++basis_[k].span;
            }
        }
    }

    Points samples_;
    std::vector<double> parameters_;
    double tolerance_;
    KnotInsertion insertion_;
    std::size_t maxControlPoints_;
    BSpline curve_;
    std::vector<SampleBasis> basis_;
    std::vector<bool> basisCurrent_;
    std::vector<double> spanError_;
    std::vector<double> spanWorstParameter_;
    std::size_t worstSample_ = 0;
};

/// The coarse samples' corrected parameters, interpolated linearly for the
/// samples between them (all samples are equally spaced in arc length).
std::vector<double> refinedParameters(const std::vector<double>& coarse, std::size_t stride) {
    std::vector<double> fine;
    fine.reserve((coarse.size() - 1) * stride + 1);
    for (std::size_t c = 0; c + 1 < coarse.size(); ++c) {
        for (std::size_t r = 0; r < stride; ++r) {
            fine.push_back(coarse[c] + (coarse[c + 1] - coarse[c]) * static_cast<double>(r) / static_cast<double>(stride));
        }
    }
    fine.push_back(1.0);
    return fine;
}

/// A least-squares fit and its samples' corrected parameters on the curve's
/// [0, 1] (sample k is at arc length k / (samples - 1) of the points).
struct StretchFit {
    CurveFitResult fit;
    std::vector<double> parameters;
    std::size_t worstSample = 0;  ///< the sample farthest from the curve
    bool atCap = false;           ///< the control point cap stopped it
};

StretchFit runFit(ApproximationFit& fit) {
    CurveFitResult result = fit.run();
    return {std::move(result), fit.releaseParameters(), fit.worstSample(), fit.atCap()};
}

/// Least squares with knot insertion, coarse samples first, then all of them.
StretchFit fitWithinTolerance(const Points& points, double tolerance, int maxControlPoints) {
    const SamplingPlan plan = planSampling(polylineLength(points), tolerance);
    Points samples = resampleByArcLength(points, plan.intervals);
    const auto cap = static_cast<std::size_t>(std::max(maxControlPoints, 0));
    const std::vector<double> oneSpan = {0.0, 0.0, 0.0, 0.0, 1.0, 1.0, 1.0, 1.0};
    if (plan.coarseStride == 1) {
        std::vector<double> parameters = chordLengthParameters(samples);
        ApproximationFit fit(std::move(samples), std::move(parameters), oneSpan, tolerance, cap,
                             KnotInsertion::WorstSpan);
        return runFit(fit);
    }
    Points coarseSamples;
    for (std::size_t k = 0; k < samples.size(); k += plan.coarseStride) {
        coarseSamples.push_back(samples[k]);
    }
    std::vector<double> coarseParameters = chordLengthParameters(coarseSamples);
    ApproximationFit coarse(std::move(coarseSamples), std::move(coarseParameters), oneSpan, tolerance, cap,
                            KnotInsertion::WorstSpan);
    const CurveFitResult coarseFit = coarse.run();
    std::vector<double> parameters = refinedParameters(coarse.parameters(), plan.coarseStride);
    ApproximationFit fine(std::move(samples), std::move(parameters), coarseFit.curve.knots, tolerance, cap,
                          KnotInsertion::EveryFailingSpan);
    return runFit(fine);
}

// ---------------------------------------------------------------------------
// Corner breaks.
//
// At a sharp corner of the points the least-squares cubic follows the turn
// with a cluster of very short spans (kMinSamplesPerSpan), and there it can
// fold back along the stroke or make a small loop while every sample stays
// within the tolerance: parameter correction lets the samples slide along
// the curve, so nothing keeps the curve from passing them out of order.
// Seen along the sweep, such a curve crosses itself where the stroke does
// not, and so does its ruled surface (the soak's SelfIntersectingStroke on
// the calibration cube, seed 7250107, just after a 111-degree corner, and
// on the plank, seed 8037099). Such a fit is split at the sharpest point of
// the stroke near the crossing; each stretch is fitted alone and the
// stretches are joined there by a knot of multiplicity 3, so the curve
// keeps the corner instead of rounding it with a cluster of short spans.
// The same corner frees a fit that stopped above the tolerance with knots
// to spare (a span at a corner too short to split: 3.5% of the soak's
// sharp strokes, up to 2.2 tolerances off). A fit that crosses itself
// nowhere the points do not and is within the tolerance is returned as it
// was; of the fits with corners the best is kept if it is better.

/// Rounds of breaks: a round breaks at every loop found and in every
/// stretch above the tolerance. A stretch refitted after a break is sampled
/// anew and can fail elsewhere, which the next round mends, so the best fit
/// of all rounds is kept (a soak stroke above the tolerance needs up to
/// three). The bounds keep a fit that crosses itself for another reason (the
/// points nearly touch somewhere) from being cut into many stretches.
constexpr int kMaxCornerBreakRounds = 4;
constexpr std::size_t kMaxCornerBreaks = 16;
/// The polyline checked for crossings has at most this many segments: eight
/// per sample at the largest sample count, room for the spans' control
/// polygons (which bound their arcs) to be longer than the curve.
constexpr double kMaxCrossingCheckSegments = 8.0 * static_cast<double>(kMaxSampleIntervals);
/// A piece of the check's polyline whose tangent turns by 90 degrees or more
/// is halved up to this many times: 1/65536 of a piece, far below the
/// smallest loop seen (1/45 of one).
constexpr int kMaxFoldSubdivisions = 16;
/// Nor is a piece shorter than this fraction of the check's spacing halved
/// (the depth's resolution on a piece of that spacing): below it a span's
/// tangent can be rounding alone. A stroke drawn along the sweep direction
/// projects to a curve 1e-13 across whose every piece "turns": halved to
/// the full depth, it made 65,827 points, and the crossing check over them
/// took 10 s (fuzz_cut, tests/fuzz/corpus/cut/timeout-stroke-along-the-sweep).
constexpr double kFinestFoldPiece = 1.0 / 65536.0;

/// The plane across the sweep direction, where crossings of the curve are
/// crossings of its ruled surface.
class SweepView {
public:
    explicit SweepView(const glm::dvec3& sweep) {
        const double length = glm::length(sweep);
        const glm::dvec3 axis = length > 0.0 && std::isfinite(length) ? sweep / length : glm::dvec3(0.0, 0.0, 1.0);
        const glm::dvec3 helper = std::abs(axis.x) < 0.9 ? glm::dvec3(1.0, 0.0, 0.0) : glm::dvec3(0.0, 1.0, 0.0);
        across_ = glm::normalize(glm::cross(axis, helper));
        up_ = glm::cross(axis, across_);
    }

    /// Linear (no origin), so it maps a curve's polynomial coefficients too.
    [[nodiscard]] glm::dvec2 operator()(const glm::dvec3& p) const {
        return {glm::dot(p, across_), glm::dot(p, up_)};
    }

private:
    glm::dvec3 across_{0.0};
    glm::dvec3 up_{0.0};
};

/// Where the curve crosses itself seen along the sweep: two curve parameters.
struct CurveCrossing {
    double first = 0.0;
    double second = 0.0;
    glm::dvec2 point{0.0};
};

/// One span of the curve in the plane, as a cubic in its local parameter s.
struct PlanarSpan {
    std::array<glm::dvec2, 4> c{};

    [[nodiscard]] glm::dvec2 point(double s) const { return c[0] + s * (c[1] + s * (c[2] + s * c[3])); }
    [[nodiscard]] glm::dvec2 tangent(double s) const { return c[1] + s * (2.0 * c[2] + 3.0 * s * c[3]); }
    [[nodiscard]] glm::dvec2 bend(double s) const { return 2.0 * c[2] + 6.0 * s * c[3]; }

    /// At least the length of the piece [a, b] of [0, 1]: a bound on the
    /// tangent's size over [0, 1] times b - a.
    [[nodiscard]] double lengthBound(double a, double b) const {
        return (glm::length(c[1]) + 2.0 * glm::length(c[2]) + 3.0 * glm::length(c[3])) * (b - a);
    }

    /// Whether the tangent turns by less than 90 degrees over [a, b]: the
    /// tangent is a quadratic whose Bezier points over [a, b] are h0, h1, h2,
    /// and it stays in their cone, so pairwise acute is enough. Such a piece
    /// cannot loop, and a chord stands for it in the crossing check.
    [[nodiscard]] bool turnsLittle(double a, double b) const {
        const glm::dvec2 h0 = tangent(a), h2 = tangent(b), h1 = h0 + 0.5 * (b - a) * bend(a);
        return glm::dot(h0, h1) > 0.0 && glm::dot(h1, h2) > 0.0 && glm::dot(h0, h2) > 0.0;
    }
};

/// A polyline through points of the curve in the plane, with their curve parameters.
struct PlanarPolyline {
    std::vector<glm::dvec2> points;
    std::vector<double> parameters;
};

/// Appends the start of piece [a, b] of a span on [u0, u1], halving a piece
/// whose tangent turns by 90 degrees or more (up to `depth` times, and not
/// below `finest` long): near a cusp, a loop far smaller than the spacing
/// (soak: 0.03 px across between samples 1.4 px apart) then still gets
/// points inside it.
void appendPiece(const PlanarSpan& span, double u0, double u1, double a, double b, int depth, double finest,
                 PlanarPolyline& line) {
    if (depth > 0 && span.lengthBound(a, b) > finest && !span.turnsLittle(a, b)) {
        const double middle = 0.5 * (a + b);
        appendPiece(span, u0, u1, a, middle, depth - 1, finest, line);
        appendPiece(span, u0, u1, middle, b, depth - 1, finest, line);
        return;
    }
    line.points.push_back(span.point(a));
    line.parameters.push_back(u0 + a * (u1 - u0));
}

/// The crossings of the curve with itself seen along the sweep, found on a
/// polyline through points of it about `spacing` apart (each span in pieces
/// by the length of its control polygon, which bounds its arc; pieces that
/// turn sharply halved).
std::vector<CurveCrossing> curveCrossings(const BSpline& curve, const SweepView& view, double spacing) {
    const std::vector<PolynomialSpan> spans = toPowerBasis(curve);
    std::vector<PlanarSpan> planar(spans.size());
    std::vector<double> polygonLength(spans.size());
    double total = 0.0;
    for (std::size_t i = 0; i < spans.size(); ++i) {
        std::array<glm::dvec2, 4>& c = planar[i].c;
        for (std::size_t k = 0; k < c.size(); ++k) c[k] = view(spans[i].coefficients[k]);
        const glm::dvec2 b1 = c[0] + c[1] / 3.0, b2 = c[0] + (2.0 * c[1] + c[2]) / 3.0, b3 = c[0] + c[1] + c[2] + c[3];
        polygonLength[i] = glm::distance(c[0], b1) + glm::distance(b1, b2) + glm::distance(b2, b3);
        total += polygonLength[i];
    }
    spacing = std::max(spacing, total / kMaxCrossingCheckSegments);
    PlanarPolyline line;
    const auto expected = static_cast<std::size_t>(total / spacing) + spans.size() + 1;
    line.points.reserve(expected);
    line.parameters.reserve(expected);
    for (std::size_t i = 0; i < spans.size(); ++i) {
        const double pieces = std::max(1.0, std::ceil(polygonLength[i] / spacing));
        for (double k = 0.0; k < pieces; k += 1.0) {
            appendPiece(planar[i], spans[i].u0, spans[i].u1, k / pieces, (k + 1.0) / pieces, kMaxFoldSubdivisions,
                        kFinestFoldPiece * spacing, line);
        }
    }
    line.points.push_back(view(evaluate(curve, domainEnd(curve))));
    line.parameters.push_back(domainEnd(curve));
    // A position is a segment and the fraction along it; one at the very end
    // of the last segment (a fraction that rounds to 1, or a sum that rounds
    // up to the next whole number) is that segment's end, not a segment past
    // the polyline (fuzz_cut: a read past the parameters).
    const auto parameterAt = [&](double position) {
        const std::size_t i = std::min(static_cast<std::size_t>(position), line.parameters.size() - 2);
        return line.parameters[i] + (position - static_cast<double>(i)) * (line.parameters[i + 1] - line.parameters[i]);
    };
    std::vector<CurveCrossing> crossings;
    for (const detail::PolylineCrossing& c : detail::polylineCrossings(line.points, 2.0 * spacing)) {
        crossings.push_back({parameterAt(c.first), parameterAt(c.second), c.point});
    }
    return crossings;
}

/// The stretches' fits joined into one curve, with each sample's curve
/// parameter and arc length along the points.
struct JoinedFit {
    CurveFitResult fit;
    std::vector<double> parameters;
    std::vector<double> arcs;
};

class CornerBreakFit {
public:
    CornerBreakFit(const Points& points, double tolerance, const FitOptions& options)
        : points_(points), tolerance_(tolerance), maxControlPoints_(options.maxControlPoints),
          view_(options.sweepDirection), arcs_(points.size(), 0.0) {
        for (std::size_t i = 1; i < points_.size(); ++i) arcs_[i] = arcs_[i - 1] + glm::distance(points_[i - 1], points_[i]);
        spacing_ = arcs_.back() / static_cast<double>(planSampling(arcs_.back(), tolerance_).intervals);
    }

    CurveFitResult run() {
        breaks_ = {0, points_.size() - 1};
        refit();
        std::vector<CurveCrossing> loops = loopsOf(stretches_.front().fit.curve);
        if (loops.empty() && !anyStretchImprovable()) {
            return std::move(stretches_.front().fit);  // the common case: the fit as it was
        }
        JoinedFit current = join();
        JoinedFit best = current;
        std::size_t bestLoops = loops.size();
        for (int round = 0; round < kMaxCornerBreakRounds && addBreaks(loops, current); ++round) {
            refit();
            JoinedFit next = join();
            std::vector<CurveCrossing> nextLoops = loopsOf(next.fit.curve);
            if (improves(next, nextLoops.size(), best, bestLoops)) {
                best = next;
                bestLoops = nextLoops.size();
            }
            current = std::move(next);
            loops = std::move(nextLoops);
        }
        return std::move(best.fit);
    }

private:
    /// The crossings of the curve with itself that the stroke's points do not have.
    [[nodiscard]] std::vector<CurveCrossing> loopsOf(const BSpline& curve) {
        std::vector<CurveCrossing> loops = curveCrossings(curve, view_, kFitCrossingCheckSpacing * spacing_);
        std::erase_if(loops, [&](const CurveCrossing& c) { return strokeCrossesNear(c.point); });
        return loops;
    }

    /// A stretch the fit left above the tolerance with knots to spare: a
    /// span at a sharp corner too short to split (kMinSamplesPerSpan), which
    /// a corner there frees.
    [[nodiscard]] bool improvable(const StretchFit& stretch) const {
        return stretch.fit.maxError > tolerance_ && !stretch.atCap;
    }
    [[nodiscard]] bool anyStretchImprovable() const {
        return std::any_of(stretches_.begin(), stretches_.end(), [&](const StretchFit& s) { return improvable(s); });
    }

    /// A fit with breaks replaces one with fewer if it has fewer loops, or
    /// as many and less error beyond the tolerance, within the control point
    /// cap: the corners never make a fit worse.
    [[nodiscard]] bool improves(const JoinedFit& next, std::size_t nextLoops, const JoinedFit& best,
                                std::size_t bestLoops) const {
        if (next.fit.curve.control.size() > static_cast<std::size_t>(std::max(maxControlPoints_, kCubic + 1))) {
            return false;
        }
        if (nextLoops != bestLoops) return nextLoops < bestLoops;
        const auto excess = [&](const JoinedFit& fit) { return std::max(fit.fit.maxError - tolerance_, 0.0); };
        return excess(next) < excess(best);
    }

    /// A break at the sharpest corner near every loop and near the worst
    /// sample of every stretch above the tolerance. False if none was added.
    bool addBreaks(const std::vector<CurveCrossing>& loops, const JoinedFit& joined) {
        std::vector<std::size_t> corners;
        for (const CurveCrossing& loop : loops) {
            // The samples on both sides of the loop's stretch of the curve.
            const std::vector<double>& t = joined.parameters;
            const auto after = static_cast<std::size_t>(std::upper_bound(t.begin(), t.end(), loop.first) - t.begin());
            const auto before = static_cast<std::size_t>(std::lower_bound(t.begin(), t.end(), loop.second) - t.begin());
            if (const std::optional<std::size_t> corner =
                    sharpestCorner(joined.arcs[after > 0 ? after - 1 : 0], joined.arcs[std::min(before, t.size() - 1)])) {
                corners.push_back(*corner);
            }
        }
        for (std::size_t i = 0; i < stretches_.size(); ++i) {
            if (!improvable(stretches_[i])) continue;
            const auto [from, to] = bounds_[i];
            const double along = static_cast<double>(stretches_[i].worstSample) /
                                 static_cast<double>(stretches_[i].fit.samples.size() - 1);
            const double arc = arcs_[from] + along * (arcs_[to] - arcs_[from]);
            if (const std::optional<std::size_t> corner = sharpestCorner(arc, arc)) corners.push_back(*corner);
        }
        bool added = false;
        for (const std::size_t corner : corners) {
            if (breaks_.size() - 2 >= kMaxCornerBreaks) break;
            const auto at = std::lower_bound(breaks_.begin(), breaks_.end(), corner);
            if (*at == corner) continue;  // two loops at one corner
            breaks_.insert(at, corner);
            added = true;
        }
        return added;
    }

    bool strokeCrossesNear(const glm::dvec2& point) {
        const double reach = kFitCrossingMatchSpacings * spacing_;
        if (!strokeCrossings_) {
            std::vector<glm::dvec2> planar;
            planar.reserve(points_.size());
            for (const glm::dvec3& p : points_) planar.push_back(view_(p));
            strokeCrossings_ = detail::polylineCrossings(planar, reach);
        }
        return std::any_of(strokeCrossings_->begin(), strokeCrossings_->end(),
                           [&](const detail::PolylineCrossing& c) { return glm::distance(c.point, point) <= reach; });
    }

    /// The inner point of the stroke, not a break yet, that turns most from
    /// the point before the segment holding arc length `fromArc` to the point
    /// after the segment holding `toArc` (where the fit folds, the samples of
    /// a whole segment can crowd into a sliver of the curve, so the corner to
    /// keep can be a segment away from the samples around the loop).
    [[nodiscard]] std::optional<std::size_t> sharpestCorner(double fromArc, double toArc) const {
        const std::size_t first = segmentAt(fromArc);
        const std::size_t last = segmentAt(toArc) + 2;
        std::optional<std::size_t> corner;
        double sharpest = -1.0;
        for (std::size_t v = std::max<std::size_t>(first, 2) - 1; v <= std::min(last, points_.size() - 2); ++v) {
            if (std::binary_search(breaks_.begin(), breaks_.end(), v)) continue;
            const glm::dvec2 in = view_(points_[v] - points_[v - 1]), out = view_(points_[v + 1] - points_[v]);
            const double turn = std::atan2(std::abs(in.x * out.y - in.y * out.x), glm::dot(in, out));
            if (turn > sharpest) {
                sharpest = turn;
                corner = v;
            }
        }
        return corner;
    }

    /// The segment (index of its first point) holding arc length `arc`.
    [[nodiscard]] std::size_t segmentAt(double arc) const {
        const auto next = static_cast<std::size_t>(std::upper_bound(arcs_.begin(), arcs_.end(), arc) - arcs_.begin());
        return std::clamp<std::size_t>(next, 1, points_.size() - 1) - 1;
    }

    /// Fits every stretch between breaks that has no fit yet; the control
    /// point cap is shared by length.
    void refit() {
        std::vector<StretchFit> stretches;
        std::vector<std::pair<std::size_t, std::size_t>> bounds;
        for (std::size_t i = 0; i + 1 < breaks_.size(); ++i) {
            const std::pair<std::size_t, std::size_t> stretch{breaks_[i], breaks_[i + 1]};
            const auto old = std::find(bounds_.begin(), bounds_.end(), stretch);
            if (old != bounds_.end()) {
                stretches.push_back(std::move(stretches_[static_cast<std::size_t>(old - bounds_.begin())]));
            } else {
                const Points part(points_.begin() + static_cast<std::ptrdiff_t>(stretch.first),
                                  points_.begin() + static_cast<std::ptrdiff_t>(stretch.second) + 1);
                const double share = (arcs_[stretch.second] - arcs_[stretch.first]) / arcs_.back();
                const auto cap = static_cast<int>(std::lround(share * static_cast<double>(maxControlPoints_)));
                stretches.push_back(fitWithinTolerance(part, tolerance_, std::max(cap, kCubic + 1)));
            }
            bounds.push_back(stretch);
        }
        stretches_ = std::move(stretches);
        bounds_ = std::move(bounds);
    }

    /// The stretches as one curve on [0, 1], each on its share of the
    /// stroke's length, sharing its end point with the next (both fits
    /// interpolate the break point exactly).
    [[nodiscard]] JoinedFit join() const {
        JoinedFit joined;
        BSpline& curve = joined.fit.curve;
        curve.degree = kCubic;
        curve.knots.assign(kCubic + 1, 0.0);
        for (std::size_t i = 0; i < stretches_.size(); ++i) {
            const CurveFitResult& part = stretches_[i].fit;
            const auto [from, to] = bounds_[i];
            const bool last = i + 1 == stretches_.size();
            const double u0 = arcs_[from] / arcs_.back(), u1 = last ? 1.0 : arcs_[to] / arcs_.back();
            for (std::size_t k = kCubic + 1; k + kCubic + 1 < part.curve.knots.size(); ++k) {
                curve.knots.push_back(u0 + (u1 - u0) * part.curve.knots[k]);
            }
            curve.knots.insert(curve.knots.end(), last ? kCubic + 1 : kCubic, u1);
            const std::size_t skip = i == 0 ? 0 : 1;  // the break point, already there
            curve.control.insert(curve.control.end(), part.curve.control.begin() + static_cast<std::ptrdiff_t>(skip),
                                 part.curve.control.end());
            const std::size_t samples = part.samples.size();
            for (std::size_t k = skip; k < samples; ++k) {
                const double along = static_cast<double>(k) / static_cast<double>(samples - 1);
                joined.fit.samples.push_back(part.samples[k]);
                joined.parameters.push_back(u0 + (u1 - u0) * stretches_[i].parameters[k]);
                joined.arcs.push_back(arcs_[from] + along * (arcs_[to] - arcs_[from]));
            }
            joined.fit.maxError = std::max(joined.fit.maxError, part.maxError);
        }
        return joined;
    }

    const Points& points_;
    double tolerance_;
    int maxControlPoints_;
    SweepView view_;
    std::vector<double> arcs_;  ///< arc length at each point
    double spacing_ = 0.0;      ///< the whole stroke's sample spacing
    std::vector<std::size_t> breaks_;
    std::vector<StretchFit> stretches_;
    std::vector<std::pair<std::size_t, std::size_t>> bounds_;  ///< each stretch's first and last point
    std::optional<std::vector<detail::PolylineCrossing>> strokeCrossings_;
};

[[maybe_unused]] bool allFinite(const Points& points) {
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
    return CornerBreakFit(distinct, std::max(tolerance, 0.0), options).run();
}

}  // namespace freecut
