// SPDX-License-Identifier: MIT
/// Structure-aware fuzzing of HDF5 inputs: a valid file is described as a list of datasets and
/// attributes (a template), the fuzz input decides how each one is damaged (deleted, given
/// another type, shape or values, replaced by a group), and the result is written with the
/// project's own H5File, so that the reader under test opens a well-formed HDF5 file.
///
/// Why not the raw bytes: the reader's logic (missing objects, wrong types, shapes and values) is
/// what is ours to get right; HDF5's decoder of the on-disk format is not. Tried on the same
/// reader (raw bytes mutated from a valid /prepared file, 2 × 150 s): libhdf5 1.10.8 leaks inside
/// its decoder on corrupted files, so LeakSanitizer stops the run within seconds on a report that
/// is not ours (without leak detection, RSS grows to 0.9 GB in 2000 inputs), and it covered 818
/// edges against about 2000 for this approach (prepared_state_fuzz, 400 s).
#pragma once

#include "core/io/h5_file.hpp"

#include <fuzzer/FuzzedDataProvider.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace fuzz {

/// One dataset (name empty) or attribute (`name` on the object `object`) of a template file.
struct H5Entry {
    enum class Type { Float64, Int64, UInt64, String };
    std::string object;
    std::string name;
    Type type = Type::Float64;
    core::io::Shape shape;         ///< dataset shape, or {} / {n} for a scalar / vector attribute
    std::vector<double> numbers;   ///< Float64, Int64 and UInt64 values (integers stored exactly up to 2^53)
    std::vector<std::string> strings;
    bool group = false;            ///< written as an empty group instead (a damage)

    bool isAttribute() const { return !name.empty(); }
};

inline H5Entry dataset(std::string path, std::vector<double> values, core::io::Shape shape, H5Entry::Type type = H5Entry::Type::Float64)
{
    return {std::move(path), "", type, std::move(shape), std::move(values), {}, false};
}
inline H5Entry intDataset(std::string path, std::vector<double> values, core::io::Shape shape)
{
    return dataset(std::move(path), std::move(values), std::move(shape), H5Entry::Type::Int64);
}
inline H5Entry stringDataset(std::string path, std::string text)
{
    return {std::move(path), "", H5Entry::Type::String, {}, {}, {std::move(text)}, false};
}
inline H5Entry attribute(std::string object, std::string name, double value, H5Entry::Type type = H5Entry::Type::Float64)
{
    return {std::move(object), std::move(name), type, {}, {value}, {}, false};
}
inline H5Entry stringAttribute(std::string object, std::string name, std::string text)
{
    return {std::move(object), std::move(name), H5Entry::Type::String, {}, {}, {std::move(text)}, false};
}

/// Values that break careless readers: zeros, signs, non-finite numbers, the edges of int, int64
/// and double, and the small counts a shape or an index takes.
inline double interestingNumber(FuzzedDataProvider& in)
{
    static const double kValues[] = {0.0, -0.0, 1.0, -1.0, 2.0, 3.0, 0.5, 1e-300, 5e-324, -1e-300, 1e300, -1e300,
                                     std::numeric_limits<double>::max(), std::numeric_limits<double>::lowest(),
                                     std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
                                     std::numeric_limits<double>::quiet_NaN(), 2147483647.0, -2147483648.0, 4294967296.0,
                                     9.2233720368547758e18, -9.2233720368547758e18, 1.8446744073709552e19, 1e12, 1e-3, 4e-4};
    return kValues[in.ConsumeIntegralInRange<std::size_t>(0, std::size(kValues) - 1)];
}

/// Integral-valued numbers survive an Int64 or UInt64 entry; others are truncated toward zero and
/// clamped to the type's range here, so that the writer gets a representable value.
inline double representable(double value, H5Entry::Type type)
{
    if (type == H5Entry::Type::Float64 || type == H5Entry::Type::String) return value;
    if (std::isnan(value)) return 0.0;
    const double lowest = type == H5Entry::Type::Int64 ? -9.2233720368547758e18 : 0.0;
    const double highest = type == H5Entry::Type::Int64 ? 9.2233720368547748e18 : 1.8446744073709550e19;
    return std::trunc(std::fmin(std::fmax(value, lowest), highest));
}

/// Applies the damages the fuzz input asks for: each is a choice of entry and of what happens to
/// it, so that a short input can reach any entry. An empty input leaves the file intact.
inline void damage(std::vector<H5Entry>& entries, FuzzedDataProvider& in)
{
    while (in.remaining_bytes() > 0) {
        H5Entry& e = entries[in.ConsumeIntegralInRange<std::size_t>(0, entries.size() - 1)];
        switch (in.ConsumeIntegralInRange<int>(0, 7)) {
        case 0: // delete
            e.object.clear();
            break;
        case 1: // another type
            e.type = static_cast<H5Entry::Type>(in.ConsumeIntegralInRange<int>(0, 3));
            if (e.type == H5Entry::Type::String && e.strings.empty()) e.strings.assign(std::max<std::size_t>(1, e.numbers.size()), "1");
            if (e.type != H5Entry::Type::String && e.numbers.empty()) e.numbers.assign(std::max<std::size_t>(1, e.strings.size()), 1.0);
            break;
        case 2: { // another shape: rank 0-3, at most 512 elements
            core::io::Shape shape;
            const int rank = in.ConsumeIntegralInRange<int>(0, e.isAttribute() ? 1 : 3);
            core::Index count = 1;
            for (int r = 0; r < rank; ++r) {
                shape.push_back(in.ConsumeIntegralInRange<core::Index>(0, 8));
                count *= shape.back();
            }
            e.shape = shape;
            e.numbers.resize(static_cast<std::size_t>(count), e.numbers.empty() ? 1.0 : e.numbers.front());
            e.strings.resize(static_cast<std::size_t>(count), e.strings.empty() ? std::string("1") : e.strings.front());
            break;
        }
        case 3: // a value from the interesting set
        case 4:
            if (!e.numbers.empty()) e.numbers[in.ConsumeIntegralInRange<std::size_t>(0, e.numbers.size() - 1)] = interestingNumber(in);
            break;
        case 5: // an arbitrary value
            if (!e.numbers.empty())
                e.numbers[in.ConsumeIntegralInRange<std::size_t>(0, e.numbers.size() - 1)] = in.ConsumeFloatingPoint<double>();
            break;
        case 6: // another text
            if (!e.strings.empty()) e.strings[in.ConsumeIntegralInRange<std::size_t>(0, e.strings.size() - 1)] = in.ConsumeRandomLengthString(512);
            break;
        case 7: // a group where the dataset was
            e.group = !e.isAttribute();
            break;
        }
    }
}

/// Writes `entries` (skipping deleted ones) to `path` with H5File. Entries the writer refuses
/// (an attribute on an object that became a dataset's group, a shape H5File rejects) are left
/// out: the file is whatever a damaged but well-formed writer could have produced.
inline void writeEntries(const std::vector<H5Entry>& entries, const std::string& path)
{
    using core::io::Shape;
    core::io::H5File file = core::io::H5File::create(path);
    for (const H5Entry& e : entries) {
        if (e.object.empty()) continue;
        try {
            if (e.group) {
                file.createGroup(e.object);
                continue;
            }
            std::vector<double> numbers;
            std::vector<std::int64_t> ints;
            for (double x : e.numbers) {
                numbers.push_back(representable(x, e.type));
                ints.push_back(static_cast<std::int64_t>(representable(x, H5Entry::Type::Int64)));
            }
            if (e.isAttribute()) {
                const bool scalar = e.shape.empty();
                switch (e.type) {
                case H5Entry::Type::Float64:
                    if (scalar && !numbers.empty()) file.setAttribute(e.object, e.name, numbers.front());
                    else file.setAttribute(e.object, e.name, numbers);
                    break;
                case H5Entry::Type::Int64:
                    if (scalar && !ints.empty()) file.setAttribute(e.object, e.name, ints.front());
                    else file.setAttribute(e.object, e.name, ints);
                    break;
                case H5Entry::Type::UInt64:
                    if (!numbers.empty()) file.setAttribute(e.object, e.name, static_cast<std::uint64_t>(numbers.front()));
                    break;
                case H5Entry::Type::String:
                    if (scalar && !e.strings.empty()) file.setAttribute(e.object, e.name, e.strings.front());
                    else file.setAttribute(e.object, e.name, e.strings);
                    break;
                }
                continue;
            }
            switch (e.type) {
            case H5Entry::Type::Float64:
                file.writeDataset(e.object, std::span<const double>(numbers), e.shape, "1");
                break;
            case H5Entry::Type::Int64:
            case H5Entry::Type::UInt64: // H5File writes no unsigned datasets
                file.writeDataset(e.object, std::span<const std::int64_t>(ints), e.shape, "1");
                break;
            case H5Entry::Type::String:
                if (e.shape.empty() && !e.strings.empty()) file.writeString(e.object, e.strings.front());
                else file.writeStrings(e.object, e.strings);
                break;
            }
        } catch (const core::InputError&) {
            // e.g. an attribute on a path that is now a dataset of another entry: left out.
        } catch (const std::invalid_argument&) {
            // a shape whose product differs from the value count: left out.
        }
    }
    file.commit();
}

} // namespace fuzz
