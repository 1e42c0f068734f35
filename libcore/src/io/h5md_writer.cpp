// SPDX-License-Identifier: MIT
/// H5mdWriter: H5MD 1.1 metadata, particle elements, Lees–Edwards conventions and snapshots.
#include "core/io/h5md_writer.hpp"
#include "core/io/provenance.hpp"

#include "core/version.hpp"

#include <algorithm>
#include <array>
#include <cstdlib>
#include <map>
#include <stdexcept>

namespace core::io {
namespace {

constexpr const char* kParticles = "/particles/all";
constexpr const char* kLeesEdwards = "/parameters/lees_edwards";
constexpr const char* kVelocityUnit = "m s-1";

/// How the stored positions and images give absolute positions under Lees–Edwards
/// (formats.md §5.4: H5MD defines R = r + L·image only for cuboid boxes).
constexpr const char* kUnwrapRule =
    "Positions are wrapped into the sliding brick [0,Lx)x[0,Ly)x[0,Lz); image counts the "
    "periodic images crossed since the start. Vorticity: z_unwrapped = z + Lz*image_z exactly. "
    "Gradient: y_unwrapped = y + Ly*image_y exactly. Flow: x is NOT unwrappable by images alone: "
    "each crossing of a y face (image_y += n, n = +-1) also shifts x by -n*offset(t) at the "
    "crossing time t (offset = gamma(t)*Ly folded into [0,Lx)), and the x wrap that follows "
    "counts whole Lx in image_x, so the continuous x = x + Lx*image_x + sum over crossings of "
    "n*offset(t_crossing). Reconstruct x displacements by integrating velocities, or use the "
    "non-affine displacement. box/edges holds the same lattice as a triclinic cell with "
    "xy = offset folded into [-Lx/2,Lx/2); positions are not folded into that cell.";

std::string authorName(const RunMetadata& metadata)
{
    if (!metadata.author.empty()) return metadata.author;
    const char* user = std::getenv("USER");
    return user != nullptr && *user != '\0' ? user : "unknown";
}

std::string joinElement(const char* group, const char* name)
{
    return std::string(group) + "/" + name;
}

} // namespace

Mat3 cellEdges(const Box& box)
{
    const Vec3& length = box.length();
    double tilt = box.offset();
    if (tilt >= 0.5 * length.x()) tilt -= length.x();
    Mat3 edges = Mat3::Zero();
    edges(0, 0) = length.x();
    edges(1, 0) = tilt;
    edges(1, 1) = length.y();
    edges(2, 2) = length.z();
    return edges;
}

Eigen::Matrix3Xd labVelocity(const ParticleSystem& particles, double shearRate)
{
    Eigen::Matrix3Xd lab = particles.velocity;
    lab.row(kFlowAxis) += shearRate * particles.position.row(kGradientAxis);
    return lab;
}

std::string configurationText(const std::vector<std::pair<std::string, std::string>>& options)
{
    std::string top;
    std::vector<std::string> sectionOrder;
    std::map<std::string, std::string> sections;
    for (const auto& [key, value] : options) {
        const std::size_t dot = key.find('.');
        if (dot == std::string::npos) {
            top += key + " = " + value + "\n";
            continue;
        }
        const std::string section = key.substr(0, dot);
        if (!sections.contains(section)) sectionOrder.push_back(section);
        sections[section] += key.substr(dot + 1) + " = " + value + "\n";
    }
    std::string text = top;
    for (const auto& section : sectionOrder) {
        if (!text.empty()) text += "\n";
        text += "[" + section + "]\n" + sections[section];
    }
    return text;
}

H5mdWriter::H5mdWriter(H5File& file, const ParticleSystem& particles,
                       const RunMetadata& metadata)
    : file_(file), particleCount_(particles.size()), rotation_(particles.hasRotation())
{
    const Index n = particleCount_;
    if (n <= 0) throw std::invalid_argument("H5mdWriter: the particle system is empty");
    if (!file.isWritable()) {
        throw InputError("HDF5 file '" + file.path() + "': H5mdWriter needs a writable file");
    }
    const bool resumed = file.hasObject("/h5md");
    if (resumed) {
        const std::string species = joinElement(kParticles, "species");
        const Shape stored = file.hasObject(species) ? file.datasetShape(species) : Shape{};
        if (stored != Shape{n}) {
            throw InputError("HDF5 file '" + file.path() + "': resuming a run of " +
                             (stored.empty() ? std::string("?") : std::to_string(stored[0])) +
                             " particles with " + std::to_string(n));
        }
        if (file.hasObject(joinElement(kParticles, "angular_velocity")) != rotation_) {
            throw InputError("HDF5 file '" + file.path() + "': resuming a run " +
                             (rotation_ ? "without" : "with") + " angular velocities " +
                             (rotation_ ? "with" : "without") + " them");
        }
    }

    // H5MD root group (h5md.mdwn) and the units module.
    file.setAttribute("/h5md", "version", std::vector<std::int64_t>{1, 1});
    file.setAttribute("/h5md/author", "name", authorName(metadata));
    file.setAttribute("/h5md/creator", "name", "grantherm");
    const std::string codeVersion =
        metadata.codeVersion.empty() ? std::string(core::codeVersion()) : metadata.codeVersion;
    file.setAttribute("/h5md/creator", "version", codeVersion);
    file.setAttribute("/h5md/modules/units", "version", std::vector<std::int64_t>{1, 0});
    file.setAttribute("/h5md/modules/units", "system", "SI");

    // Run identity (style §3.9).
    file.setAttribute("/", "schema_version", metadata.schemaVersion);
    file.setAttribute("/", "program", metadata.program);
    file.setAttribute("/", "code_version", codeVersion);
    if (!resumed || !file.hasAttribute("/", "created_utc")) {
        file.setAttribute("/", "created_utc", utcNow());
    } else {
        file.setAttribute("/", "resumed_utc", utcNow());
    }
    file.setAttribute("/", "seed", metadata.seed);

    // Resolved configuration: attributes for lookup, INI text for re-running.
    file.createGroup("/parameters");
    for (const auto& [key, value] : metadata.configuration) {
        file.setAttribute("/parameters", key, value);
    }
    file.writeString("/parameters/configuration", configurationText(metadata.configuration), "",
                     "resolved configuration as INI text");
    file.createGroup("/parameters/units");
    for (const auto& [key, unit] : metadata.units) {
        file.setAttribute("/parameters/units", key, unit);
    }

    file.setAttribute(kLeesEdwards, "flow_axis", kFlowAxis);
    file.setAttribute(kLeesEdwards, "gradient_axis", kGradientAxis);
    file.setAttribute(kLeesEdwards, "vorticity_axis", kVorticityAxis);
    file.setAttribute(kLeesEdwards, "representation", "sliding_brick");
    file.setAttribute(kLeesEdwards, "unwrap_rule", kUnwrapRule);

    // Time-independent particle data; the particle id is the column index 0..N−1.
    Eigen::Matrix<std::int64_t, Eigen::Dynamic, 1> species = particles.species.cast<std::int64_t>();
    Eigen::Matrix<std::int64_t, Eigen::Dynamic, 1> ids =
        Eigen::Matrix<std::int64_t, Eigen::Dynamic, 1>::LinSpaced(n, 0, n - 1);
    const auto count = static_cast<std::size_t>(n);
    file.writeDataset(joinElement(kParticles, "species"),
                      std::span<const std::int64_t>(species.data(), count), {n}, "",
                      "0 = small, 1 = large");
    file.setAttribute(joinElement(kParticles, "species"), "names",
                      std::vector<std::string>{"small", "large"});
    file.writeDataset(joinElement(kParticles, "id"),
                      std::span<const std::int64_t>(ids.data(), count), {n}, "",
                      "particle index (column of the ParticleSystem)");
    file.writeDataset(joinElement(kParticles, "radius"),
                      std::span<const double>(particles.radius.data(), count), {n}, "m");
    file.writeDataset(joinElement(kParticles, "mass"),
                      std::span<const double>(particles.mass.data(), count), {n}, "kg");

    const std::string box = joinElement(kParticles, "box");
    file.setAttribute(box, "dimension", 3);
    file.setAttribute(box, "boundary",
                      std::vector<std::string>{"periodic", "periodic", "periodic"});

    // Snapshot elements: position owns step/time, the others hard-link them.
    position_ = &file.series(joinElement(kParticles, "position"), {n, 3}, "m",
                             "position wrapped into the sliding brick [0, L)");
    image_ = &file.linkedSeries(joinElement(kParticles, "image"), *position_, {n, 3}, "",
                                "periodic images crossed; see /parameters/lees_edwards unwrap_rule",
                                SeriesType::Int32);
    velocity_ = &file.linkedSeries(joinElement(kParticles, "velocity"), *position_, {n, 3},
                                   kVelocityUnit, "lab-frame velocity v = c + shear_rate*y*e_x");
    file.setAttribute(velocity_->path(), "frame", "lab");
    peculiarVelocity_ =
        &file.linkedSeries(joinElement(kParticles, "peculiar_velocity"), *position_, {n, 3},
                           kVelocityUnit, "peculiar velocity c = v - shear_rate*y*e_x");
    file.setAttribute(peculiarVelocity_->path(), "frame", "peculiar");
    if (rotation_) {
        angularVelocity_ = &file.linkedSeries(joinElement(kParticles, "angular_velocity"),
                                              *position_, {n, 3}, "rad s-1", "angular velocity");
    }
    edges_ = &file.linkedSeries(box + "/edges", *position_, {3, 3}, "m",
                                "rows a=(Lx,0,0), b=(xy,Ly,0), c=(0,0,Lz); xy folded offset");
    strain_ = &file.linkedSeries("/observables/strain", *position_, {}, "",
                                 "cumulative shear strain (not folded)");
    shearRate_ = &file.linkedSeries("/observables/shear_rate", *position_, {}, "s-1",
                                    "shear rate");

    if (resumed) {
        Index complete = position_->frames();
        for (const Series* s : snapshotSeries()) complete = std::min(complete, s->frames());
        std::vector<Series*> all = snapshotSeries();
        // Linked series first: a clock shorter than its linked series cannot be read past its end.
        for (auto it = all.rbegin(); it != all.rend(); ++it) {
            if ((*it)->frames() > complete) (*it)->truncate(complete);
        }
    }
}

std::vector<Series*> H5mdWriter::snapshotSeries() const
{
    std::vector<Series*> all{position_, image_, velocity_, peculiarVelocity_};
    if (angularVelocity_ != nullptr) all.push_back(angularVelocity_);
    all.push_back(edges_);
    all.push_back(strain_);
    all.push_back(shearRate_);
    return all;
}

void H5mdWriter::writeSnapshot(Index step, double time, const ParticleSystem& particles,
                               const Box& box, double shearRate)
{
    if (particles.size() != particleCount_ || particles.hasRotation() != rotation_) {
        throw std::invalid_argument("H5mdWriter::writeSnapshot: the file holds " +
                                    std::to_string(particleCount_) + " particles" +
                                    (rotation_ ? " with" : " without") +
                                    " rotation; got " + std::to_string(particles.size()) +
                                    (particles.hasRotation() ? " with" : " without"));
    }
    const char* startStrain = "cumulative_strain_at_start";
    if (position_->frames() == 0 && !file_.hasAttribute(kLeesEdwards, startStrain)) {
        file_.setAttribute(kLeesEdwards, startStrain, box.strain());
    }

    // Matrix3X* are column-major 3×N, i.e. exactly the C-ordered [N][3] H5MD expects.
    position_->append(step, time, particles.position.data());
    image_->append(step, time, particles.image.data());
    const Eigen::Matrix3Xd lab = labVelocity(particles, shearRate);
    velocity_->append(step, time, lab.data());
    peculiarVelocity_->append(step, time, particles.velocity.data());
    if (angularVelocity_ != nullptr) {
        angularVelocity_->append(step, time, particles.angularVelocity.data());
    }
    // Mat3 is column-major; the transpose's storage is the row-major [3][3] with rows a, b, c.
    const Mat3 edgesTransposed = cellEdges(box).transpose();
    edges_->append(step, time, edgesTransposed.data());
    const double strain = box.strain();
    strain_->append(step, time, &strain);
    shearRate_->append(step, time, &shearRate);
}

Series& H5mdWriter::observable(const std::string& name, const std::vector<Index>& frameShape,
                               const std::string& unit, const std::string& description)
{
    if (name.empty() || name.find('/') != std::string::npos) {
        throw std::invalid_argument("observable name '" + name + "' must be non-empty without '/'");
    }
    return file_.series("/observables/" + name, frameShape, unit, description);
}

Index H5mdWriter::snapshots() const { return position_->frames(); }

void H5mdWriter::discardFramesAfter(Index step)
{
    // Every series under /observables, linked ones before the clocks they read from.
    std::vector<Series*> observables;
    for (const std::string& name : file_.childNames("/observables")) {
        Series& s = file_.series("/observables/" + name);
        if (s.clock() != position_) observables.push_back(&s);
    }
    std::stable_partition(observables.begin(), observables.end(),
                          [](const Series* s) { return s->clock() != nullptr; });
    for (Series* s : observables) s->truncate(s->framesUpToStep(step));

    const Index keep = position_->framesUpToStep(step);
    std::vector<Series*> all = snapshotSeries();
    for (auto it = all.rbegin(); it != all.rend(); ++it) {
        if ((*it)->frames() > keep) (*it)->truncate(keep);
    }
}

void H5mdWriter::flush() { file_.flush(); }

} // namespace core::io
