// SPDX-License-Identifier: MIT
/// Checkpoint groups and files.
#include "core/io/checkpoint.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <limits>
#include <string_view>
#include <system_error>
#include <type_traits>

namespace core::io {

namespace {

std::span<const double> span(const Eigen::Matrix3Xd& m) { return {m.data(), static_cast<std::size_t>(m.size())}; }

Shape shapeOf(const Eigen::Matrix3Xd& m) { return {static_cast<Index>(m.cols()), 3}; }

/// Shortest decimal that reads back to `x` (messages).
std::string text(double x)
{
    std::array<char, 32> buffer{};
    const auto [end, ec] = std::to_chars(buffer.data(), buffer.data() + buffer.size(), x);
    return ec == std::errc() ? std::string(buffer.data(), end) : "?";
}
std::string text(std::int64_t k) { return std::to_string(k); }

/// The state group of a file under validation: every rejection names the file and the group.
class StateReader {
public:
    StateReader(const H5File& file, std::string group) : file_(file), group_(std::move(group)) {}

    [[noreturn]] void fail(const std::string& what) const
    {
        throw InputError("checkpoint '" + file_.path() + "' " + group_ + ": " + what);
    }
    void require(bool ok, const std::string& what) const
    {
        if (!ok) fail(what);
    }

    /// `name`: 3 × n finite numbers.
    Eigen::Matrix3Xd columns(const std::string& name, Index n) const
    {
        const auto array = file_.readDoubles(group_ + "/" + name);
        require(static_cast<Index>(array.values.size()) == 3 * n,
                name + " holds " + std::to_string(array.values.size()) + " numbers; expected " + std::to_string(3 * n));
        require(std::all_of(array.values.begin(), array.values.end(), [](double x) { return std::isfinite(x); }),
                name + " holds a number that is not finite");
        Eigen::Matrix3Xd out(3, n);
        std::copy(array.values.begin(), array.values.end(), out.data());
        return out;
    }

    /// `name`: n numbers, each `ok`; `allowed` says which in messages.
    template <class T, class Ok>
    std::vector<T> values(const std::string& name, Index n, Ok ok, const char* allowed) const
    {
        std::vector<T> v;
        if constexpr (std::is_same_v<T, double>) v = file_.readDoubles(group_ + "/" + name).values;
        else v = file_.readInts(group_ + "/" + name).values;
        require(n < 0 || static_cast<Index>(v.size()) == n,
                name + " holds " + std::to_string(v.size()) + " numbers; expected " + std::to_string(n));
        for (std::size_t k = 0; k < v.size(); ++k)
            if (!ok(v[k])) fail(name + " [" + std::to_string(k) + "] = " + text(v[k]) + "; allowed: " + allowed);
        return v;
    }

    /// Attribute `name` as a double satisfying `ok`.
    template <class Ok>
    double real(const char* name, Ok ok, const char* allowed) const
    {
        const double x = file_.doubleAttribute(group_, name);
        if (!ok(x)) fail(std::string(name) + " = " + text(x) + "; allowed: " + allowed);
        return x;
    }

private:
    const H5File& file_;
    std::string group_;
};

bool finite(double x) { return std::isfinite(x); }
bool finiteNonNegative(double x) { return x >= 0.0 && std::isfinite(x); }
bool finitePositive(double x) { return x > 0.0 && std::isfinite(x); }

/// Fault injection for the checkpoint test: GRANTHERM_KILL_DURING_CHECKPOINT=k kills the process
/// (SIGKILL, like `kill -9`) half-way through writing the k-th checkpoint file of this process.
void maybeDieMidWrite()
{
    static int written = 0;
    ++written;
    if (const char* k = std::getenv("GRANTHERM_KILL_DURING_CHECKPOINT"); k && std::atoi(k) == written)
        std::raise(SIGKILL);
}

} // namespace

void writeState(H5File& file, const std::string& group, const SimulationState& s,
                const std::map<std::string, double>& counters)
{
    const ParticleSystem& p = s.particles;
    const Index n = p.size();
    file.createGroup(group);
    file.setAttribute(group, "checkpoint_version", kCheckpointVersion);
    file.setAttribute(group, "particles", static_cast<std::int64_t>(n));
    file.setAttribute(group, "rotation", static_cast<std::int64_t>(p.hasRotation() ? 1 : 0));
    file.writeDataset(group + "/position", span(p.position), shapeOf(p.position), "m");
    file.writeDataset(group + "/velocity", span(p.velocity), shapeOf(p.velocity), "m s-1", "peculiar velocity");
    file.writeDataset(group + "/force", span(p.force), shapeOf(p.force), "N");
    std::vector<std::int64_t> image(p.image.data(), p.image.data() + p.image.size());
    file.writeDataset(group + "/image", std::span<const std::int64_t>(image), Shape{n, 3}, "1");
    file.writeDataset(group + "/radius", std::span<const double>(p.radius.data(), static_cast<std::size_t>(n)), Shape{n}, "m");
    file.writeDataset(group + "/mass", std::span<const double>(p.mass.data(), static_cast<std::size_t>(n)), Shape{n}, "kg");
    std::vector<std::int64_t> species(p.species.data(), p.species.data() + n);
    file.writeDataset(group + "/species", std::span<const std::int64_t>(species), Shape{n}, "1");
    if (p.hasRotation()) {
        file.writeDataset(group + "/angular_velocity", span(p.angularVelocity), shapeOf(p.angularVelocity), "rad s-1");
        file.writeDataset(group + "/torque", span(p.torque), shapeOf(p.torque), "N m");
    }
    const std::vector<double> box{s.box.length().x(), s.box.length().y(), s.box.length().z()};
    file.writeDataset(group + "/box_length", std::span<const double>(box), Shape{3}, "m");
    // The offset is stored as well as the strain: it was folded step by step and cannot be
    // recomputed from the strain without changing its last bits.
    file.setAttribute(group, "box_offset", s.box.offset());
    file.setAttribute(group, "strain", s.box.strain());
    file.setAttribute(group, "time_step", s.timeStep);
    file.setAttribute(group, "shear_rate", s.shearRate);
    file.setAttribute(group, "drag", s.drag);
    file.setAttribute(group, "time", s.time);
    file.setAttribute(group, "step", static_cast<std::int64_t>(s.step));
    file.setAttribute(group, "skin", s.skin);
    std::vector<std::int64_t> pairs;
    pairs.reserve(2 * s.neighbors.pairs.size());
    for (const auto& pair : s.neighbors.pairs) {
        pairs.push_back(pair.i);
        pairs.push_back(pair.j);
    }
    file.writeDataset(group + "/neighbor_pairs", std::span<const std::int64_t>(pairs),
                      Shape{static_cast<Index>(s.neighbors.pairs.size()), 2}, "1");
    file.writeDataset(group + "/neighbor_reference_position", span(s.neighbors.referencePosition),
                      shapeOf(s.neighbors.referencePosition), "m");
    file.setAttribute(group, "neighbor_reference_strain", s.neighbors.referenceStrain);
    file.setAttribute(group, "neighbor_max_radius", s.neighbors.maxRadius);
    file.setAttribute(group, "neighbor_builds", static_cast<std::int64_t>(s.neighbors.builds));
    file.writeDataset(group + "/contact_history", std::span<const double>(s.history),
                      Shape{static_cast<Index>(s.history.size())}, "m", "tangential springs per pair slot");
    file.setAttribute(group, "has_bath", static_cast<std::int64_t>(s.bath ? 1 : 0));
    if (s.bath) {
        file.setAttribute(group, "bath_temperature", s.bath->temperature);
        file.setAttribute(group, "bath_friction", s.bath->friction);
        file.setAttribute(group, "bath_seed", s.bathSeed);
        std::vector<std::int64_t> noise(s.noise.begin(), s.noise.end());
        file.writeDataset(group + "/noise_state", std::span<const std::int64_t>(noise), Shape{static_cast<Index>(noise.size())}, "1");
    }
    std::vector<std::string> names;
    for (const auto& [key, value] : counters) {
        file.setAttribute(group, "counter." + key, value);
        names.push_back(key);
    }
    if (!names.empty()) file.setAttribute(group, "counter_names", names);
}

SimulationState readState(const H5File& file, const std::string& group, std::map<std::string, double>* counters)
{
    if (!file.hasObject(group)) throw InputError("checkpoint: the file has no group " + group);
    const StateReader in(file, group);
    const std::int64_t version = file.intAttribute(group, "checkpoint_version");
    in.require(version == kCheckpointVersion,
               "version " + std::to_string(version) + " is not the supported " + std::to_string(kCheckpointVersion));
    // Pair indices are int32; the count is checked against the positions before anything of size
    // n is allocated.
    const std::int64_t particles = file.intAttribute(group, "particles");
    in.require(particles >= 1 && particles <= std::numeric_limits<std::int32_t>::max(),
               "particles = " + std::to_string(particles) + "; allowed: 1 to 2^31 - 1");
    const Index n = particles;
    const Eigen::Matrix3Xd position = in.columns("position", n);
    SimulationState s;
    s.particles = ParticleSystem(n);
    ParticleSystem& p = s.particles;
    p.position = position;
    p.velocity = in.columns("velocity", n);
    p.force = in.columns("force", n);
    constexpr auto kIntMax = std::numeric_limits<int>::max();
    const auto image = in.values<std::int64_t>("image", 3 * n, [](std::int64_t k) { return k >= -kIntMax && k <= kIntMax; },
                                               "an int");
    for (Index k = 0; k < 3 * n; ++k) p.image.data()[k] = static_cast<int>(image[static_cast<std::size_t>(k)]);
    const auto radius = in.values<double>("radius", n, finitePositive, "> 0, finite");
    const auto mass = in.values<double>("mass", n, finitePositive, "> 0, finite");
    const auto species = in.values<std::int64_t>("species", n, [](std::int64_t k) { return k == kSmall || k == kLarge; },
                                                 "0 (small) or 1 (large)");
    for (Index k = 0; k < n; ++k) {
        p.radius[k] = radius[static_cast<std::size_t>(k)];
        p.mass[k] = mass[static_cast<std::size_t>(k)];
        p.inverseMass[k] = 1.0 / mass[static_cast<std::size_t>(k)];
        p.species[k] = static_cast<int>(species[static_cast<std::size_t>(k)]);
    }
    if (file.intAttribute(group, "rotation") != 0) {
        p.enableRotation();
        p.angularVelocity = in.columns("angular_velocity", n);
        p.torque = in.columns("torque", n);
    }
    const auto box = file.readDoubles(group + "/box_length").values;
    in.require(box.size() == 3, "box_length must hold 3 numbers");
    in.require(finitePositive(box[0]) && finitePositive(box[1]) && finitePositive(box[2]), "box_length must be > 0 and finite");
    s.box = Box(Vec3(box[0], box[1], box[2]));
    // Positions are wrapped into [0, L) as they are written; one box length either side is
    // allowed, and keeps the image counts of the next wrap small.
    for (Index i = 0; i < n; ++i)
        for (int a = 0; a < 3; ++a)
            in.require(p.position(a, i) >= -box[a] && p.position(a, i) < 2.0 * box[a],
                       "position of particle " + std::to_string(i) + " lies outside the box");
    const double strain = in.real("strain", finite, "finite");
    const double offset = in.real("box_offset", [&](double x) { return x >= 0.0 && x < box[0]; }, "in [0, L_x)");
    s.box.restore(strain, offset);
    s.timeStep = in.real("time_step", finiteNonNegative, ">= 0, finite");
    s.shearRate = in.real("shear_rate", finite, "finite");
    s.drag = in.real("drag", finiteNonNegative, ">= 0, finite");
    s.time = in.real("time", finite, "finite");
    s.step = file.intAttribute(group, "step");
    in.require(s.step >= 0, "step = " + std::to_string(s.step) + "; allowed: >= 0");
    s.skin = in.real("skin", finiteNonNegative, ">= 0, finite");
    const auto pairs = in.values<std::int64_t>("neighbor_pairs", -1, [&](std::int64_t k) { return k >= 0 && k < n; },
                                               "a particle index in [0, N)");
    in.require(pairs.size() % 2 == 0, "neighbor_pairs holds an odd count of indices; pairs (i, j) are required");
    s.neighbors.pairs.resize(pairs.size() / 2);
    for (std::size_t k = 0; k < s.neighbors.pairs.size(); ++k) {
        in.require(pairs[2 * k] != pairs[2 * k + 1], "neighbor pair " + std::to_string(k) + " joins a particle to itself");
        s.neighbors.pairs[k] = {static_cast<std::int32_t>(pairs[2 * k]), static_cast<std::int32_t>(pairs[2 * k + 1])};
    }
    s.neighbors.referencePosition = in.columns("neighbor_reference_position", n);
    s.neighbors.referenceStrain = in.real("neighbor_reference_strain", finite, "finite");
    s.neighbors.maxRadius = in.real("neighbor_max_radius", finiteNonNegative, ">= 0, finite");
    s.neighbors.builds = file.intAttribute(group, "neighbor_builds");
    s.history = in.values<double>("contact_history", -1, finite, "finite");
    if (file.intAttribute(group, "has_bath") != 0) {
        s.bath = integrate::Langevin{in.real("bath_temperature", finiteNonNegative, ">= 0, finite"),
                                     in.real("bath_friction", finitePositive, "> 0, finite")};
        s.bathSeed = file.uintAttribute(group, "bath_seed");
        const auto noise = in.values<std::int64_t>("noise_state", -1, [](std::int64_t b) { return b >= 0 && b <= 255; }, "a byte");
        s.noise.assign(noise.begin(), noise.end());
    }
    if (counters) {
        counters->clear();
        // Counters are the attributes counter.<key>, for the keys listed in counter_names.
        if (file.hasAttribute(group, "counter_names"))
            for (const std::string& key : file.stringVectorAttribute(group, "counter_names"))
                (*counters)[key] = file.doubleAttribute(group, "counter." + key);
    }
    return s;
}

void writeCheckpointFile(const std::string& path, const SimulationState& state, const std::map<std::string, double>& counters,
                         const std::function<void(H5File&)>& extra)
{
    H5File file = H5File::create(path);
    writeState(file, "/checkpoint", state, counters);
    maybeDieMidWrite();
    if (extra) extra(file);
    file.commit();
}

SimulationState readCheckpointFile(const std::string& path, std::map<std::string, double>& counters)
{
    const H5File file = H5File::openReadOnly(path);
    return readState(file, "/checkpoint", &counters);
}

} // namespace core::io
