// SPDX-License-Identifier: MIT
/// ProgressLine: one self-overwriting progress line with an ETA on a terminal, silent otherwise.
#pragma once

#include <chrono>
#include <iomanip>
#include <iostream>
#include <string>
#include <unistd.h>

namespace core::run {

class ProgressLine {
public:
    ProgressLine() : terminal_(isatty(STDERR_FILENO) != 0), start_(std::chrono::steady_clock::now()) {}

    /// @param fraction of the stage done, in [0, 1]; @param detail e.g. "strain 0.012, 6200 steps/s"
    void operator()(const char* stage, double fraction, const std::string& detail = "") const
    {
        if (!terminal_) return;
        const auto now = std::chrono::steady_clock::now();
        if (now - last_ < std::chrono::milliseconds(200) && fraction < 1.0) return;
        last_ = now;
        const double elapsed = std::chrono::duration<double>(now - start_).count();
        const double eta = fraction > 1e-6 ? elapsed * (1.0 - fraction) / fraction : 0.0;
        std::cerr << "\r" << std::setw(8) << stage << " " << std::fixed << std::setprecision(1)
                  << 100.0 * fraction << "%  " << detail << "  elapsed " << std::setprecision(0) << elapsed
                  << " s  ETA " << eta << " s    " << std::defaultfloat << std::flush;
    }
    void done() const
    {
        if (terminal_) std::cerr << "\r" << std::string(100, ' ') << "\r" << std::flush;
    }
    double elapsed() const
    {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    }

private:
    bool terminal_;
    std::chrono::steady_clock::time_point start_;
    mutable std::chrono::steady_clock::time_point last_{};
};

} // namespace core::run
