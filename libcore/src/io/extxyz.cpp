// SPDX-License-Identifier: MIT
/// Extended XYZ frames: lattice from the Lees–Edwards cell, lab-frame velocities, atomic writes.
#include "core/io/extxyz.hpp"

#include "core/io/h5md_writer.hpp"

#include <array>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>

namespace core::io {
namespace {

/// A double with 17 significant digits, which reads back to the same double.
std::string number(double value)
{
    std::array<char, 32> text{};
    std::snprintf(text.data(), text.size(), "%.17g", value);
    return text.data();
}

std::string frameText(const ParticleSystem& particles, const Box& box, double shearRate,
                      Index step, double time)
{
    const Index n = particles.size();
    const bool rotation = particles.hasRotation();
    const Mat3 edges = cellEdges(box);
    const Eigen::Matrix3Xd lab = labVelocity(particles, shearRate);

    std::string text = std::to_string(n) + "\n";
    text += "Lattice=\"";
    for (int row = 0; row < 3; ++row) {
        for (int col = 0; col < 3; ++col) {
            if (row > 0 || col > 0) text += ' ';
            text += number(edges(row, col));
        }
    }
    text += "\" Properties=species:S:1:pos:R:3:radius:R:1:velo:R:3";
    if (rotation) text += ":omega:R:3";
    text += ":size_class:S:1";
    text += " pbc=\"T T T\" time=" + number(time) + " step=" + std::to_string(step) +
            " strain=" + number(box.strain()) + " shear_rate=" + number(shearRate) + "\n";

    // `text += ' '; text += ...` rather than `" " + ...`: the temporary concatenation trips a
    // GCC 12 -Wrestrict false positive (GCC bug 105651).
    auto field = [&text](double value) {
        text += ' ';
        text += number(value);
    };
    for (Index i = 0; i < n; ++i) {
        // `species` is read as a chemical symbol (ASE fails on anything else): X, the dummy
        // element, for every grain; the size class is the last column.
        text += 'X';
        for (int a = 0; a < 3; ++a) field(particles.position(a, i));
        field(particles.radius[i]);
        for (int a = 0; a < 3; ++a) field(lab(a, i));
        if (rotation) {
            for (int a = 0; a < 3; ++a) field(particles.angularVelocity(a, i));
        }
        text += particles.species[i] == kLarge ? " large\n" : " small\n";
    }
    return text;
}

[[noreturn]] void fail(const std::string& path, const std::string& what)
{
    throw InputError("extended XYZ file '" + path + "': " + what);
}

void writeAll(const std::string& target, const char* mode, const std::string& text,
              const std::string& pathForMessages)
{
    std::FILE* out = std::fopen(target.c_str(), mode);
    if (out == nullptr) {
        fail(pathForMessages, "cannot open '" + target + "': " + std::strerror(errno));
    }
    const bool written = std::fwrite(text.data(), 1, text.size(), out) == text.size();
    const int writeError = errno;
    const bool closed = std::fclose(out) == 0;
    if (!written || !closed) {
        fail(pathForMessages, "write error on '" + target + "': " +
                                  std::strerror(written ? errno : writeError));
    }
}

} // namespace

void writeExtendedXyz(const std::string& path, const ParticleSystem& particles, const Box& box,
                      double shearRate, Index step, double time, bool append)
{
    const Index n = particles.size();
    if (particles.velocity.cols() != n || particles.radius.size() != n ||
        particles.species.size() != n) {
        fail(path, "particle arrays have inconsistent sizes (N = " + std::to_string(n) + ")");
    }
    const std::string text = frameText(particles, box, shearRate, step, time);
    if (append) {
        writeAll(path, "ab", text, path);
        return;
    }
    const std::string tmpPath = path + ".tmp";
    try {
        writeAll(tmpPath, "wb", text, path);
    } catch (...) {
        std::remove(tmpPath.c_str());
        throw;
    }
    if (std::rename(tmpPath.c_str(), path.c_str()) != 0) {
        const int error = errno;
        std::remove(tmpPath.c_str());
        fail(path, "cannot rename '" + tmpPath + "': " + std::strerror(error));
    }
}

} // namespace core::io
