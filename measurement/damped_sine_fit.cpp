#include "measurement/damped_sine_fit.h"

#include "common/errors.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace forkbench {

namespace {

const double kPi = std::acos(-1.0);

struct Projection {
    Eigen::MatrixXd basis;        ///< filtered basis functions over the whole record, one per column
    Eigen::MatrixXd coefficients; ///< columns x channels
    Eigen::VectorXd residual;     ///< stacked over channels, fitted rows only
    double cost = 0;
};

class Projector {
public:
    explicit Projector(const DampedSineProblem& p) : p_(p) {
        const std::size_t n = p.channels.front().size();
        rows_ = p.fitEnd - p.fitBegin;
        data_.resize(static_cast<Eigen::Index>(rows_), static_cast<Eigen::Index>(p.channels.size()));
        for (std::size_t h = 0; h < p.channels.size(); ++h)
            for (std::size_t k = 0; k < rows_; ++k) data_(k, h) = p.channels[h][p.fitBegin + k];
        samples_ = n;
    }

    /// Columns ordered (onset s, line i, cos|sin).
    Projection project(const std::vector<DampedSineLine>& lines) const {
        const std::size_t onsets = p_.onsetTimes_s.size();
        const std::size_t columns = 2 * lines.size() * onsets;
        Projection out;
        out.basis.resize(static_cast<Eigen::Index>(samples_), static_cast<Eigen::Index>(columns));
        std::vector<double> u(samples_), v(samples_);
        std::size_t col = 0;
        for (std::size_t s = 0; s < onsets; ++s)
            for (const auto& line : lines) {
                const double w = 2.0 * kPi * line.frequency_hz;
                for (std::size_t k = 0; k < samples_; ++k) {
                    const double t = p_.startTime_s + static_cast<double>(k) / p_.sampleRate_hz - p_.onsetTimes_s[s];
                    const double e = t >= 0 ? std::exp(-line.decayRate_1ps * t) : 0.0;
                    u[k] = e * std::cos(w * t);
                    v[k] = e * std::sin(w * t);
                }
                for (const auto* f : {&u, &v}) {
                    const std::vector<double> g = p_.filter ? p_.filter(*f) : *f;
                    for (std::size_t k = 0; k < samples_; ++k) out.basis(k, col) = g[k];
                    ++col;
                }
            }
        const Eigen::MatrixXd rows = out.basis.middleRows(static_cast<Eigen::Index>(p_.fitBegin),
                                                          static_cast<Eigen::Index>(rows_));
        out.coefficients = rows.colPivHouseholderQr().solve(data_);
        const Eigen::MatrixXd r = data_ - rows * out.coefficients;
        out.residual = Eigen::Map<const Eigen::VectorXd>(r.data(), r.size());
        out.cost = out.residual.squaredNorm();
        return out;
    }

    double dataSquaredNorm() const { return data_.squaredNorm(); }
    std::size_t rows() const { return rows_; }

private:
    const DampedSineProblem& p_;
    Eigen::MatrixXd data_;
    std::size_t rows_ = 0;
    std::size_t samples_ = 0;
};

void validate(const DampedSineProblem& p, const std::vector<DampedSineLine>& initial) {
    if (p.channels.empty() || p.channels.front().empty())
        throw InputError("damped-sine fit: no channels or empty channels");
    const std::size_t n = p.channels.front().size();
    for (std::size_t h = 1; h < p.channels.size(); ++h)
        if (p.channels[h].size() != n)
            throw InputError("damped-sine fit: channel " + std::to_string(h) + " has " +
                             std::to_string(p.channels[h].size()) + " samples, channel 0 has " + std::to_string(n));
    if (!(p.sampleRate_hz > 0)) throw InputError("damped-sine fit: sample rate must be positive");
    if (p.fitBegin >= p.fitEnd || p.fitEnd > n)
        throw InputError("damped-sine fit: fit range [" + std::to_string(p.fitBegin) + ", " +
                         std::to_string(p.fitEnd) + ") is empty or beyond " + std::to_string(n) + " samples");
    const double end_s = p.startTime_s + static_cast<double>(n) / p.sampleRate_hz;
    if (p.onsetTimes_s.empty()) throw InputError("damped-sine fit: at least one onset time is needed");
    for (double tau : p.onsetTimes_s)
        if (!(tau >= p.startTime_s && tau < end_s)) {
            std::ostringstream msg;
            msg << "damped-sine fit: onset " << tau << " s lies outside the record [" << p.startTime_s
                << ", " << end_s << ") s";
            throw InputError(msg.str());
        }
    if (initial.empty()) throw InputError("damped-sine fit: no initial lines");
    for (const auto& line : initial)
        if (!(line.frequency_hz >= p.minFrequency_hz && line.frequency_hz <= p.maxFrequency_hz)) {
            std::ostringstream msg;
            msg << "damped-sine fit: initial frequency " << line.frequency_hz << " Hz is outside ["
                << p.minFrequency_hz << ", " << p.maxFrequency_hz << "] Hz";
            throw InputError(msg.str());
        }
    const std::size_t columns = 2 * initial.size() * p.onsetTimes_s.size();
    if (p.fitEnd - p.fitBegin < 2 * columns)
        throw InputError("damped-sine fit: " + std::to_string(p.fitEnd - p.fitBegin) +
                         " samples are too few for " + std::to_string(columns) + " amplitudes");
}

std::vector<DampedSineLine> clampLines(std::vector<DampedSineLine> lines, const DampedSineProblem& p) {
    for (auto& line : lines) {
        line.frequency_hz = std::clamp(line.frequency_hz, p.minFrequency_hz, p.maxFrequency_hz);
        line.decayRate_1ps = std::clamp(line.decayRate_1ps, 0.0, kPi * line.frequency_hz);
    }
    return lines;
}

std::vector<DampedSineLine> step(const std::vector<DampedSineLine>& lines, const Eigen::VectorXd& delta) {
    std::vector<DampedSineLine> out = lines;
    for (std::size_t i = 0; i < out.size(); ++i) {
        out[i].frequency_hz += delta(static_cast<Eigen::Index>(2 * i));
        out[i].decayRate_1ps += delta(static_cast<Eigen::Index>(2 * i + 1));
    }
    return out;
}

}  // namespace

DampedSineFit fitDampedSines(const DampedSineProblem& problem, const std::vector<DampedSineLine>& initial) {
    validate(problem, initial);
    const Projector projector(problem);
    const Eigen::Index parameters = static_cast<Eigen::Index>(2 * initial.size());

    std::vector<DampedSineLine> lines = clampLines(initial, problem);
    Projection current = projector.project(lines);
    double lambda = 1e-3;
    DampedSineFit fit;
    const int maxIterations = 200;
    for (fit.iterations = 0; fit.iterations < maxIterations; ++fit.iterations) {
        Eigen::MatrixXd jacobian(current.residual.size(), parameters);
        for (Eigen::Index j = 0; j < parameters; ++j) {
            Eigen::VectorXd d = Eigen::VectorXd::Zero(parameters);
            const DampedSineLine& line = lines[static_cast<std::size_t>(j / 2)];
            const double value = j % 2 == 0 ? line.frequency_hz : line.decayRate_1ps;
            const double h = 1e-6 * std::max(1.0, std::abs(value));
            d(j) = h;
            jacobian.col(j) = (projector.project(step(lines, d)).residual - current.residual) / h;
        }
        const Eigen::MatrixXd normal = jacobian.transpose() * jacobian;
        const Eigen::VectorXd gradient = jacobian.transpose() * current.residual;
        bool improved = false;
        Eigen::VectorXd delta;
        Projection trial;
        std::vector<DampedSineLine> trialLines;
        for (int attempt = 0; attempt < 30 && !improved; ++attempt) {
            Eigen::MatrixXd damped = normal;
            damped.diagonal() += lambda * (normal.diagonal().array() + 1e-12 * normal.diagonal().maxCoeff()).matrix();
            delta = damped.ldlt().solve(-gradient);
            trialLines = clampLines(step(lines, delta), problem);
            trial = projector.project(trialLines);
            if (trial.cost < current.cost) {
                improved = true;
                lambda = std::max(lambda / 3.0, 1e-12);
            } else {
                lambda *= 4.0;
            }
        }
        if (!improved) {
            fit.converged = true;  // no descent direction left at this precision
            break;
        }
        const double decrease = (current.cost - trial.cost) / std::max(current.cost, 1e-300);
        double largestStep = 0;
        for (std::size_t i = 0; i < lines.size(); ++i)
            largestStep = std::max(largestStep, std::abs(trialLines[i].frequency_hz - lines[i].frequency_hz));
        lines = trialLines;
        current = std::move(trial);
        if (decrease < 1e-12 && largestStep < 1e-7) {
            fit.converged = true;
            break;
        }
    }

    fit.lines = lines;
    const std::size_t channels = problem.channels.size(), onsets = problem.onsetTimes_s.size();
    fit.amplitude.assign(channels, std::vector<std::vector<std::complex<double>>>(
                                       onsets, std::vector<std::complex<double>>(lines.size())));
    fit.filteredComponent.assign(channels, std::vector<std::vector<double>>(
                                               lines.size(), std::vector<double>(current.basis.rows(), 0.0)));
    for (std::size_t h = 0; h < channels; ++h)
        for (std::size_t s = 0; s < onsets; ++s)
            for (std::size_t i = 0; i < lines.size(); ++i) {
                const Eigen::Index col = static_cast<Eigen::Index>(2 * (s * lines.size() + i));
                const double a = current.coefficients(col, static_cast<Eigen::Index>(h));
                const double b = current.coefficients(col + 1, static_cast<Eigen::Index>(h));
                // a cos(wt) + b sin(wt) = Re((a - i b) exp(i w t))
                fit.amplitude[h][s][i] = {a, -b};
                for (Eigen::Index k = 0; k < current.basis.rows(); ++k)
                    fit.filteredComponent[h][i][static_cast<std::size_t>(k)] +=
                        a * current.basis(k, col) + b * current.basis(k, col + 1);
            }
    const double rows = static_cast<double>(projector.rows() * channels);
    fit.residualRms = std::sqrt(current.cost / rows);
    fit.explainedFraction = 1.0 - current.cost / std::max(projector.dataSquaredNorm(), 1e-300);
    return fit;
}

}  // namespace forkbench
