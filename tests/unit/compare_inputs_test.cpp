// SPDX-License-Identifier: MIT
/// compare's readers (compare/inputs.cpp) on damaged inputs: each is refused with an InputError
/// naming the file and what is wrong, never another exception or undefined behaviour (cases found
/// by tests/fuzz/compare_inputs_fuzz.cpp).
#include "inputs.hpp"

#include "core/io/h5_file.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace {

using core::io::H5File;
using ::testing::HasSubstr;

std::string tempPath(const std::string& name)
{
    return (std::filesystem::path(::testing::TempDir()) / ("grantherm_compare_" + name)).string();
}

void writeDoubles(H5File& f, const std::string& path, const std::vector<double>& values, const core::io::Shape& shape)
{
    f.writeDataset(path, std::span<const double>(values), shape, "1");
}

/// What readShear needs from a shear_md output: 2 spheres in a 1 mm cube, T_eff, the energy series.
void writeShear(H5File& f)
{
    f.setAttribute("/", "program", "shear_md");
    f.setAttribute("/", "schema_version", 1);
    writeDoubles(f, "/particles/all/radius", {1e-4, 1e-4}, {2});
    writeDoubles(f, "/particles/all/box/edges/value", {1e-3, 0, 0, 0, 1e-3, 0, 0, 0, 1e-3}, {1, 3, 3});
    for (const char* name : {"/results/all/T_eff", "/results/all/T_eff_err", "/results/pressure", "/results/shear_rate"})
        writeDoubles(f, name, {1.0}, {});
    writeDoubles(f, "/observables/elastic_energy/value", {1, 2, 3, 4}, {4});
    writeDoubles(f, "/observables/elastic_energy/time", {1, 2, 3, 4}, {4});
}

/// Writes a shear_md output, lets `damage` change it, and returns readShear's InputError message.
std::string shearError(const std::string& name, const std::function<void(H5File&)>& damage)
{
    const std::string path = tempPath(name);
    H5File f = H5File::create(path);
    writeShear(f);
    damage(f);
    f.commit();
    try {
        compare::readShear(path);
    } catch (const core::InputError& e) {
        return e.what();
    }
    return "";
}

} // namespace

TEST(CompareInputs, IntactShearOutputReads)
{
    EXPECT_EQ(shearError("intact.h5", [](H5File&) {}), "");
}

// Found by fuzzing: an empty /particles/all/radius passed systemSize (N = 0, φ = 0) and readShear
// then dereferenced max_element of the empty vector.
TEST(CompareInputs, EmptyRadiusIsAnInputError)
{
    const std::string message = shearError("no_radius.h5", [](H5File& f) { writeDoubles(f, "/particles/all/radius", {}, {0}); });
    EXPECT_THAT(message, HasSubstr("/particles/all/radius is empty (no particles)"));
    EXPECT_THAT(message, HasSubstr(tempPath("no_radius.h5")));
}

// A zero box gave φ = inf (or NaN with zero radii), which checkSameSystem's tolerance test lets through.
TEST(CompareInputs, VolumeFractionThatIsNotFiniteIsAnInputError)
{
    EXPECT_THAT(shearError("flat_box.h5",
                           [](H5File& f) { writeDoubles(f, "/particles/all/box/edges/value", {1e-3, 0, 0, 0, 0, 0, 0, 0, 1e-3}, {1, 3, 3}); }),
                HasSubstr("a finite volume fraction > 0 is required"));
    EXPECT_THAT(shearError("zero_radius.h5", [](H5File& f) { writeDoubles(f, "/particles/all/radius", {1e-4, 0.0}, {2}); }),
                HasSubstr("every radius must be > 0 and finite"));
}

// values.at(0) of an empty result threw std::out_of_range ("vector::_M_range_check").
TEST(CompareInputs, EmptyResultIsAnInputError)
{
    EXPECT_THAT(shearError("empty_pressure.h5", [](H5File& f) { writeDoubles(f, "/results/pressure", {}, {0}); }),
                HasSubstr("result /results/pressure is empty; one number is required"));
}

// std::stod of a damaged /parameters string threw std::invalid_argument ("stod").
TEST(CompareInputs, EnsembleParameterThatIsNotANumberIsAnInputError)
{
    const std::string path = tempPath("ensemble.h5");
    {
        H5File f = H5File::create(path);
        f.setAttribute("/", "program", "replica_exchange");
        f.setAttribute("/", "schema_version", 1);
        writeDoubles(f, "/particles/all/radius", {1e-4, 1e-4}, {2});
        writeDoubles(f, "/prepared/box_length", {1e-3, 1e-3, 1e-3}, {3});
        f.setAttribute("/ladder", "mode", "canonical");
        f.setAttribute("/ladder", "temperature_unit", 1.0);
        writeDoubles(f, "/ladder/temperature", {1, 2}, {2});
        writeDoubles(f, "/ladder/inherent/E_inherent/value", {1, 2}, {1, 2});
        writeDoubles(f, "/ladder/inherent/converged/value", {1, 1}, {1, 2});
        const std::vector<std::int64_t> step{10};
        f.writeDataset("/ladder/inherent/E_inherent/step", std::span<const std::int64_t>(step), {1}, "1");
        f.setAttribute("/parameters", "measure.discard", "a fifth");
        f.setAttribute("/parameters", "run.steps", "100");
        f.commit();
    }
    try {
        compare::readEnsemble(path, 2);
        ADD_FAILURE() << "a damaged measure.discard was accepted";
    } catch (const core::InputError& e) {
        EXPECT_THAT(e.what(), HasSubstr("/parameters measure.discard = 'a fifth' is not a finite number"));
    }
}
