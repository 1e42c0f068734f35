// SPDX-License-Identifier: MIT
/// --help and --version for the programs that read their arguments by hand (the analysis tools).
#pragma once

#include "core/version.hpp"

#include <cstring>
#include <iostream>
#include <string>

namespace core::run {

/// When the command line holds --help (-h) or --version, prints the usage or "<program> <code
/// version>" on stdout and returns true: the program then exits with 0 before reading anything.
inline bool answersHelpOrVersion(int argc, const char* const argv[], const char* program, const std::string& usage)
{
    for (int a = 1; a < argc; ++a) {
        if (std::strcmp(argv[a], "--version") == 0) {
            std::cout << program << " " << codeVersion() << "\n";
            return true;
        }
        if (std::strcmp(argv[a], "--help") == 0 || std::strcmp(argv[a], "-h") == 0) {
            std::cout << "usage: " << usage << "\n  --help, -h   print this help\n  --version    print the code version (as written into every output file)\n";
            return true;
        }
    }
    return false;
}

} // namespace core::run
