// SPDX-License-Identifier: MIT
/// DisplacementCorrelator: multiple-time-origin averages of weighted displacement moments (MSD, AD).
#include "core/observe/time_correlator.hpp"

#include "core/observe/running_stats.hpp"

#include <algorithm>
#include <limits>
#include <string>
#include <utility>

namespace core::observe {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

void require(bool condition, const std::string& message)
{
    if (!condition)
        throw InputError("DisplacementCorrelator: " + message);
}

} // namespace

DisplacementCorrelator::DisplacementCorrelator(Index nParticles, Index maxLag, Index originStride,
                                               std::vector<Channel> channels, Index originBlocks)
    : nParticles_(nParticles), maxLag_(maxLag), originStride_(originStride),
      originBlocks_(originBlocks), channels_(std::move(channels)), ringSize_(0)
{
    require(nParticles >= 1, "nParticles = " + std::to_string(nParticles) + "; must be >= 1");
    require(maxLag >= 1, "maxLag = " + std::to_string(maxLag) + "; must be >= 1 sample");
    require(originStride >= 1,
            "originStride = " + std::to_string(originStride) + "; must be >= 1 sample");
    require(originBlocks >= 2,
            "originBlocks = " + std::to_string(originBlocks) + "; must be >= 2");
    require(!channels_.empty(), "channels is empty; at least one channel is needed");
    for (std::size_t c = 0; c < channels_.size(); ++c) {
        const Channel& ch = channels_[c];
        require(ch.weight.size() == nParticles,
                "channel '" + ch.name + "': weight has " + std::to_string(ch.weight.size()) +
                    " entries; must equal nParticles = " + std::to_string(nParticles));
        require(ch.power == 1 || ch.power == 2, "channel '" + ch.name + "': power = " +
                                                    std::to_string(ch.power) +
                                                    "; must be 1 or 2");
        for (std::size_t d = 0; d < c; ++d)
            require(channels_[d].name != ch.name,
                    "channel name '" + ch.name + "' appears twice; names must be unique");
        needsSquares_ = needsSquares_ || ch.power == 2;
    }

    ringSize_ = maxLag / originStride + 1;
    ring_.setZero(nParticles, ringSize_);
    sums_.assign(channels_.size(), Eigen::MatrixXd::Zero(maxLag + 1, 2 * originBlocks));
    counts_.setZero(maxLag + 1, 2 * originBlocks);
    displacement_.setZero(nParticles);
    squared_.setZero(nParticles);
}

void DisplacementCorrelator::mergeChunks()
{
    // Chunk j ← chunks 2j and 2j+1; reads at ≥ 2j never see a column already overwritten.
    for (Index j = 0; j < originBlocks_; ++j) {
        for (Eigen::MatrixXd& s : sums_)
            s.col(j) = s.col(2 * j) + s.col(2 * j + 1);
        counts_.col(j) = counts_.col(2 * j) + counts_.col(2 * j + 1);
    }
    for (Eigen::MatrixXd& s : sums_)
        s.rightCols(originBlocks_).setZero();
    counts_.rightCols(originBlocks_).setZero();
    chunkSize_ *= 2;
}

void DisplacementCorrelator::add(const Eigen::VectorXd& x)
{
    require(x.size() == nParticles_, "sample has " + std::to_string(x.size()) +
                                         " coordinates; must equal nParticles = " +
                                         std::to_string(nParticles_));
    const Index t = samples_;

    // - A new origin starts on every originStride-th sample; its chunk must exist.
    if (t % originStride_ == 0) {
        const Index k = t / originStride_;
        if (k / chunkSize_ >= 2 * originBlocks_)
            mergeChunks();
        ring_.col(k % ringSize_) = x;
    }

    // - Every origin with t − maxLag ≤ t0 ≤ t gains lag t − t0; all of them are in the ring.
    const Index newest = t / originStride_;
    const Index oldestTime = std::max<Index>(0, t - maxLag_);
    const Index oldest = (oldestTime + originStride_ - 1) / originStride_;
    for (Index k = oldest; k <= newest; ++k) {
        const Index lag = t - k * originStride_;
        const Index chunk = k / chunkSize_;
        displacement_.noalias() = x - ring_.col(k % ringSize_);
        if (needsSquares_)
            squared_ = displacement_.array().square().matrix();
        for (std::size_t c = 0; c < channels_.size(); ++c) {
            const Channel& ch = channels_[c];
            const double value =
                ch.power == 1 ? ch.weight.dot(displacement_) : ch.weight.dot(squared_);
            sums_[c](lag, chunk) += value;
        }
        ++counts_(lag, chunk);
    }
    ++samples_;
}

void DisplacementCorrelator::save(StateArchive& archive, const std::string& prefix) const
{
    archive.put(prefix + "ring", ring_);
    archive.putScalar(prefix + "samples", static_cast<double>(samples_));
    archive.putScalar(prefix + "chunk_size", static_cast<double>(chunkSize_));
    archive.put(prefix + "counts", counts_.cast<double>());
    for (std::size_t c = 0; c < sums_.size(); ++c) archive.put(prefix + "sums" + std::to_string(c), sums_[c]);
}

void DisplacementCorrelator::load(const StateArchive& archive, const std::string& prefix)
{
    const Eigen::MatrixXd ring = archive.get(prefix + "ring");
    const Eigen::MatrixXd counts = archive.get(prefix + "counts");
    require(ring.rows() == ring_.rows() && ring.cols() == ring_.cols() && counts.rows() == counts_.rows() &&
                counts.cols() == counts_.cols(),
            "the checkpointed correlator '" + prefix + "' has another shape than this run's");
    ring_ = ring;
    counts_ = counts.cast<Index>();
    samples_ = archive.getIndex(prefix + "samples");
    chunkSize_ = archive.getIndex(prefix + "chunk_size");
    for (std::size_t c = 0; c < sums_.size(); ++c) sums_[c] = archive.get(prefix + "sums" + std::to_string(c));
}

void DisplacementCorrelator::checkChannel(Index channel) const
{
    require(channel >= 0 && channel < static_cast<Index>(channels_.size()),
            "channel = " + std::to_string(channel) + "; must be in [0, " +
                std::to_string(channels_.size()) + ")");
}

Eigen::VectorXd DisplacementCorrelator::mean(Index channel) const
{
    checkChannel(channel);
    const Eigen::MatrixXd& s = sums_[static_cast<std::size_t>(channel)];
    Eigen::VectorXd result(maxLag_ + 1);
    for (Index lag = 0; lag <= maxLag_; ++lag) {
        const Index n = counts_.row(lag).sum();
        result(lag) = n > 0 ? s.row(lag).sum() / static_cast<double>(n) : kNaN;
    }
    return result;
}

Eigen::VectorXd DisplacementCorrelator::standardError(Index channel) const
{
    checkChannel(channel);
    const Eigen::MatrixXd& s = sums_[static_cast<std::size_t>(channel)];
    Eigen::VectorXd result(maxLag_ + 1);
    for (Index lag = 0; lag <= maxLag_; ++lag) {
        // Origins complete lags in order, so the complete chunks are a prefix.
        RunningStats blockMeans;
        for (Index j = 0; j < counts_.cols() && counts_(lag, j) == chunkSize_; ++j)
            blockMeans.add(s(lag, j) / static_cast<double>(chunkSize_));
        result(lag) = blockMeans.naiveStandardError();
    }
    return result;
}

Index DisplacementCorrelator::origins(Index lag) const
{
    require(lag >= 0 && lag <= maxLag_,
            "lag = " + std::to_string(lag) + "; must be in [0, maxLag = " +
                std::to_string(maxLag_) + "]");
    return counts_.row(lag).sum();
}

Index DisplacementCorrelator::channelIndex(std::string_view name) const
{
    for (std::size_t c = 0; c < channels_.size(); ++c)
        if (channels_[c].name == name)
            return static_cast<Index>(c);
    throw InputError("DisplacementCorrelator: no channel named '" + std::string(name) + "'");
}

} // namespace core::observe
