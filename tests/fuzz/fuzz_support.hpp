// SPDX-License-Identifier: MIT
/// What every fuzz target shares: a private scratch directory for the files a reader opens, and
/// the rule they all check, that bad input is refused with core::InputError and nothing else.
///
/// A target catches core::InputError only. Any other exception leaves LLVMFuzzerTestOneInput,
/// std::terminate aborts, and libFuzzer keeps the input as a crash, as it does for a sanitizer
/// report, a leak or a broken invariant (fuzz::require).
#pragma once

#include "core/types.hpp"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>
#include <vector>

namespace fuzz {

/// A directory of its own for this process (fuzzers may run side by side), removed at exit.
inline const std::filesystem::path& scratchDirectory()
{
    static const std::filesystem::path dir = [] {
        std::string pattern = (std::filesystem::temp_directory_path() / "grantherm-fuzz-XXXXXX").string();
        if (mkdtemp(pattern.data()) == nullptr) {
            std::perror("grantherm fuzz: mkdtemp");
            std::abort();
        }
        std::atexit([] {
            std::error_code ignored;
            std::filesystem::remove_all(scratchDirectory(), ignored);
        });
        return std::filesystem::path(pattern);
    }();
    return dir;
}

/// `name` inside the scratch directory.
inline std::string scratchPath(const std::string& name) { return (scratchDirectory() / name).string(); }

/// Writes `size` bytes to the scratch file `name` and returns its path.
inline std::string writeScratchFile(const std::string& name, const std::uint8_t* data, std::size_t size)
{
    const std::string path = scratchPath(name);
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    out.close();
    if (!out) {
        std::perror("grantherm fuzz: cannot write the scratch file");
        std::abort();
    }
    return path;
}

/// An invariant of what a reader returned: a reader that accepts its input must hand on a state
/// the rest of the program can use. A violation is a crash for libFuzzer.
inline void require(bool holds, const char* what)
{
    if (holds) return;
    std::fprintf(stderr, "grantherm fuzz: a reader accepted its input but returned a state that breaks: %s\n", what);
    std::abort();
}

/// An InputError must say what is wrong.
inline void requireMessage(const core::InputError& e) { require(e.what() != nullptr && *e.what() != '\0', "InputError with an empty message"); }

/// The fuzz input split at NUL bytes: the first part is a text file (a scene, a schedule), the
/// others are extra command-line words. Seeds are plain text files, so they have no extra words.
struct TextAndWords {
    std::string text;
    std::vector<std::string> words;
};

inline TextAndWords splitAtNul(const std::uint8_t* data, std::size_t size)
{
    TextAndWords out;
    const std::string all(reinterpret_cast<const char*>(data), size);
    std::size_t start = all.find('\0');
    out.text = all.substr(0, start);
    while (start != std::string::npos) {
        const std::size_t next = all.find('\0', start + 1);
        out.words.push_back(all.substr(start + 1, next == std::string::npos ? std::string::npos : next - start - 1));
        start = next;
    }
    return out;
}

/// argv of `program --scene <scene file> --out <scratch out.h5> <words...>`, the way the programs
/// are run. Words that name another scene are dropped: the harness owns --scene (a scene of
/// /dev/zero or a FIFO would only hang the option parser, on any input).
class CommandLine {
public:
    CommandLine(const char* program, const std::string& scenePath, const std::vector<std::string>& words)
        : words_{program, "--scene", scenePath, "--out", scratchPath("out.h5")}
    {
        for (const std::string& w : words)
            if (w.find("scene") == std::string::npos) words_.push_back(w);
        for (const std::string& w : words_) argv_.push_back(w.c_str());
    }
    int argc() const { return static_cast<int>(argv_.size()); }
    const char* const* argv() const { return argv_.data(); }

private:
    std::vector<std::string> words_;
    std::vector<const char*> argv_;
};

} // namespace fuzz
