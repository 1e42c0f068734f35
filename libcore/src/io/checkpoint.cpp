// SPDX-License-Identifier: MIT
/// Checkpoint groups and files.
#include "core/io/checkpoint.hpp"

#include <cstdlib>
#include <csignal>
#include <string_view>

namespace core::io {

namespace {

std::span<const double> span(const Eigen::Matrix3Xd& m) { return {m.data(), static_cast<std::size_t>(m.size())}; }

Shape shapeOf(const Eigen::Matrix3Xd& m) { return {static_cast<Index>(m.cols()), 3}; }

Eigen::Matrix3Xd readColumns(const H5File& file, const std::string& path, Index n)
{
    const auto array = file.readDoubles(path);
    if (static_cast<Index>(array.values.size()) != 3 * n)
        throw InputError("checkpoint: " + path + " holds " + std::to_string(array.values.size()) +
                         " numbers; expected " + std::to_string(3 * n));
    Eigen::Matrix3Xd out(3, n);
    std::copy(array.values.begin(), array.values.end(), out.data());
    return out;
}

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
    if (file.intAttribute(group, "checkpoint_version") != kCheckpointVersion)
        throw InputError("checkpoint: version " + std::to_string(file.intAttribute(group, "checkpoint_version")) +
                         " is not the supported " + std::to_string(kCheckpointVersion));
    const Index n = file.intAttribute(group, "particles");
    SimulationState s;
    s.particles = ParticleSystem(n);
    ParticleSystem& p = s.particles;
    p.position = readColumns(file, group + "/position", n);
    p.velocity = readColumns(file, group + "/velocity", n);
    p.force = readColumns(file, group + "/force", n);
    const auto image = file.readInts(group + "/image");
    if (static_cast<Index>(image.values.size()) != 3 * n) throw InputError("checkpoint: image has the wrong size");
    for (Index k = 0; k < 3 * n; ++k) p.image.data()[k] = static_cast<int>(image.values[static_cast<std::size_t>(k)]);
    const auto radius = file.readDoubles(group + "/radius").values;
    const auto mass = file.readDoubles(group + "/mass").values;
    const auto species = file.readInts(group + "/species").values;
    if (static_cast<Index>(radius.size()) != n || static_cast<Index>(mass.size()) != n || static_cast<Index>(species.size()) != n)
        throw InputError("checkpoint: radius, mass or species has the wrong size");
    for (Index k = 0; k < n; ++k) {
        p.radius[k] = radius[static_cast<std::size_t>(k)];
        p.mass[k] = mass[static_cast<std::size_t>(k)];
        p.inverseMass[k] = 1.0 / mass[static_cast<std::size_t>(k)];
        p.species[k] = static_cast<int>(species[static_cast<std::size_t>(k)]);
    }
    if (file.intAttribute(group, "rotation") != 0) {
        p.enableRotation();
        p.angularVelocity = readColumns(file, group + "/angular_velocity", n);
        p.torque = readColumns(file, group + "/torque", n);
    }
    const auto box = file.readDoubles(group + "/box_length").values;
    if (box.size() != 3) throw InputError("checkpoint: box_length must hold 3 numbers");
    s.box = Box(Vec3(box[0], box[1], box[2]));
    s.box.restore(file.doubleAttribute(group, "strain"), file.doubleAttribute(group, "box_offset"));
    s.timeStep = file.doubleAttribute(group, "time_step");
    s.shearRate = file.doubleAttribute(group, "shear_rate");
    s.drag = file.doubleAttribute(group, "drag");
    s.time = file.doubleAttribute(group, "time");
    s.step = file.intAttribute(group, "step");
    s.skin = file.doubleAttribute(group, "skin");
    const auto pairs = file.readInts(group + "/neighbor_pairs").values;
    s.neighbors.pairs.resize(pairs.size() / 2);
    for (std::size_t k = 0; k < s.neighbors.pairs.size(); ++k)
        s.neighbors.pairs[k] = {static_cast<std::int32_t>(pairs[2 * k]), static_cast<std::int32_t>(pairs[2 * k + 1])};
    s.neighbors.referencePosition = readColumns(file, group + "/neighbor_reference_position", n);
    s.neighbors.referenceStrain = file.doubleAttribute(group, "neighbor_reference_strain");
    s.neighbors.maxRadius = file.doubleAttribute(group, "neighbor_max_radius");
    s.neighbors.builds = file.intAttribute(group, "neighbor_builds");
    s.history = file.readDoubles(group + "/contact_history").values;
    if (file.intAttribute(group, "has_bath") != 0) {
        s.bath = integrate::Langevin{file.doubleAttribute(group, "bath_temperature"), file.doubleAttribute(group, "bath_friction")};
        s.bathSeed = file.uintAttribute(group, "bath_seed");
        const auto noise = file.readInts(group + "/noise_state").values;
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
