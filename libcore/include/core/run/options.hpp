// SPDX-License-Identifier: MIT
/// Helpers shared by the programs' option tables (Boost.Program_options, header-only here so that
/// libcore itself does not link Boost): the key table type and the resolved key = value list.
#pragma once

#include "core/types.hpp"

#include <boost/program_options.hpp>

#include <charconv>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iomanip>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include <sys/statvfs.h>
#include <unistd.h>

namespace core::run {

/// One scene key: its unit and its allowed range, in one table so that --help, validation
/// messages and the output file's units cannot disagree.
struct KeySpec {
    const char* name;
    const char* unit;    ///< "" for dimensionless
    const char* allowed;
};

/// A value as a person writes it: the shortest text that reads back to the same double (0.3,
/// 5e-05), not the 17 digits a stream prints at full precision (0.29999999999999999).
template <class T>
std::string asWritten(const T& value)
{
    if constexpr (std::is_floating_point_v<T>) {
        char text[32];
        const auto end = std::to_chars(text, text + sizeof text, value).ptr;
        return std::string(text, end);
    } else {
        std::ostringstream out;
        out << value;
        return out.str();
    }
}

/// An option bound to `target`, its current value the default, shown in --help as written.
template <class T>
auto defaulted(T* target)
{
    return boost::program_options::value(target)->default_value(*target, asWritten(*target));
}

/// The --help page: the usage line, the command-line-only options (--help, --version, --out, ...),
/// then every scene key with its unit, default and allowed range.
inline std::string helpPage(const std::string& usage, const boost::program_options::options_description& commandLine,
                            const boost::program_options::options_description& keys)
{
    std::ostringstream out;
    out << "usage: " << usage << "\n\n" << commandLine << "\n" << keys << "\n";
    return out.str();
}

/// The same with the default shown as `written` (a default the code writes as 1.0 / 3.0).
template <class T>
auto defaulted(T* target, const char* written)
{
    return boost::program_options::value(target)->default_value(*target, written);
}

/// The entry of `name` in `table`. @throws std::logic_error when absent (a programming error)
inline const KeySpec& keyOf(const std::vector<KeySpec>& table, const std::string& name)
{
    for (const KeySpec& k : table)
        if (name == k.name) return k;
    throw std::logic_error("unknown key " + name);
}

/// "what [unit]; allowed: range", the help text of a key.
inline std::string helpText(const std::vector<KeySpec>& table, const char* name, const char* what)
{
    const KeySpec& k = keyOf(table, name);
    std::string text = what;
    if (*k.unit) text += std::string(" [") + k.unit + "]";
    text += std::string("; allowed: ") + k.allowed;
    return text;
}

/// Every key of `description` with the value it holds as default (describe the resolved
/// configuration, so its values are the defaults), in the description's order.
inline std::vector<std::pair<std::string, std::string>> resolvedKeys(const boost::program_options::options_description& d,
                                                                      const char* program)
{
    namespace po = boost::program_options;
    po::variables_map vm;
    const char* const argv[] = {program};
    po::store(po::parse_command_line(1, argv, d), vm);
    std::vector<std::pair<std::string, std::string>> out;
    for (const auto& option : d.options()) {
        const boost::any& v = vm[option->long_name()].value();
        std::ostringstream s;
        s << std::setprecision(17);
        if (const auto* x = boost::any_cast<double>(&v)) s << *x;
        else if (const auto* i = boost::any_cast<int>(&v)) s << *i;
        else if (const auto* n = boost::any_cast<Index>(&v)) s << *n;
        else if (const auto* u = boost::any_cast<std::uint64_t>(&v)) s << *u;
        else if (const auto* str = boost::any_cast<std::string>(&v)) s << *str;
        else throw std::logic_error("resolvedKeys: an option of an unformatted type");
        out.emplace_back(option->long_name(), s.str());
    }
    return out;
}

/// Boost.Program_options fills an error message by replacing "%name%" placeholders until none is
/// left, so a key or value that itself contains one (a scene key "a%original_token%b") never
/// ends: the message grows until memory runs out. Each '%' of the substituted text becomes "<%>",
/// which no placeholder matches, before the message is built.
inline void defusePlaceholders(boost::program_options::error_with_option_name& e)
{
    struct Access : boost::program_options::error_with_option_name {
        static std::map<std::string, std::string>& substitutions(error_with_option_name& x)
        {
            return x.*(&Access::m_substitutions);
        }
    };
    for (auto& entry : Access::substitutions(e)) {
        std::string defused;
        for (const char c : entry.second) defused += c == '%' ? std::string("<%>") : std::string(1, c);
        entry.second = defused;
    }
}

/// Parses the command line (options `cli`, which must define "scene", and `scene`) and then the
/// scene file named by --scene, if any, into bound variables. The command line is stored first:
/// Program_options keeps the first value stored, so it wins over the scene file.
/// @throws InputError for an unreadable scene file or any parse error (naming `program`'s --help)
inline void parseCommandLineAndScene(int argc, const char* const argv[],
                                     const boost::program_options::options_description& cli,
                                     const boost::program_options::options_description& scene, const char* program)
{
    namespace po = boost::program_options;
    po::options_description all;
    all.add(cli).add(scene);
    po::variables_map vm;
    try {
        po::store(po::parse_command_line(argc, argv, all), vm);
        if (vm.count("scene")) {
            const std::string path = vm["scene"].as<std::string>();
            std::ifstream in(path);
            if (!in) throw InputError("scene file '" + path + "' cannot be read (missing or unreadable)");
            po::store(po::parse_config_file(in, scene, false), vm);
        }
        po::notify(vm);
    } catch (po::error_with_option_name& e) {
        defusePlaceholders(e);
        throw InputError(std::string(e.what()) + " (" + program + " --help lists every key)");
    } catch (const po::error& e) {
        throw InputError(std::string(e.what()) + " (" + program + " --help lists every key)");
    }
}

/// --out names a file in an existing directory, and --resume has a checkpoint to continue from.
/// @throws InputError naming the option
inline void requireOutput(const std::string& out, bool resume)
{
    if (out.empty()) throw InputError("--out is missing: give the HDF5 output file");
    const std::filesystem::path dir = std::filesystem::absolute(out).parent_path();
    if (!std::filesystem::is_directory(dir))
        throw InputError("--out = '" + out + "': the directory '" + dir.string() + "' does not exist");
    // Checked before the run, not at its end: a run of hours must not end in a failed rename.
    for (const std::string& path : {out, out + ".tmp", out + ".checkpoint.h5"})
        if (std::filesystem::is_directory(path))
            throw InputError("--out = '" + out + "': '" + path + "' is a directory; allowed: a file name (the output, its .tmp and its .checkpoint.h5)");
    if (::access(dir.c_str(), W_OK) != 0)
        throw InputError("--out = '" + out + "': the directory '" + dir.string() + "' is not writable");
    struct statvfs space {};
    if (::statvfs(dir.c_str(), &space) == 0 && space.f_bavail == 0)
        throw InputError("--out = '" + out + "': the file system of '" + dir.string() + "' has no free space");
    if (resume && !std::filesystem::is_regular_file(out + ".checkpoint.h5"))
        throw InputError("--resume: no checkpoint '" + out + ".checkpoint.h5' to continue from");
}

/// The file that marks a directory as a report of ours (compare, study_report): only such a
/// directory, or an empty one, is replaced by a new report.
inline constexpr const char* kReportMarker = ".grantherm-report";

/// --out names a report directory (written to DIR.tmp first, then renamed over DIR): its parent
/// exists and is writable with free space, and DIR and DIR.tmp are each absent, empty, or a report
/// of ours (the marker, or one of `ownFiles` of an older report), so that no other directory is
/// ever removed. Checked before any input is read. @throws InputError naming the option
inline void requireOutputDirectory(const std::string& out, const std::string& program, const std::vector<std::string>& ownFiles)
{
    namespace fs = std::filesystem;
    if (out.empty()) throw InputError("--out is missing: give the report directory");
    std::string trimmed = out;
    while (trimmed.size() > 1 && trimmed.back() == '/') trimmed.pop_back();
    const fs::path dir = fs::absolute(trimmed).parent_path();
    if (!fs::is_directory(dir)) throw InputError("--out = '" + out + "': the directory '" + dir.string() + "' does not exist");
    if (::access(dir.c_str(), W_OK) != 0) throw InputError("--out = '" + out + "': the directory '" + dir.string() + "' is not writable");
    struct statvfs space {};
    if (::statvfs(dir.c_str(), &space) == 0 && space.f_bavail == 0)
        throw InputError("--out = '" + out + "': the file system of '" + dir.string() + "' has no free space");
    for (const std::string& path : {trimmed, trimmed + ".tmp"}) {
        if (!fs::exists(path)) continue;
        if (!fs::is_directory(path))
            throw InputError("--out = '" + out + "': '" + path + "' is a file; allowed: a directory name (the report, written to " +
                             trimmed + ".tmp first)");
        bool ours = fs::is_empty(path) || fs::exists(fs::path(path) / kReportMarker);
        for (const std::string& own : ownFiles) ours = ours || fs::exists(fs::path(path) / own);
        if (!ours)
            throw InputError("--out = '" + out + "': '" + path + "' exists and is not a " + program +
                             " report, and would be replaced; choose another --out, or remove it");
    }
}

/// Marks `dir` as a report of `program` (see requireOutputDirectory).
inline void markReportDirectory(const std::filesystem::path& dir, const std::string& program)
{
    std::ofstream(dir / kReportMarker) << program << "\n";
}

/// The command line of a simulation program: --help, --version, --scene, --out and --resume
/// (`extra` adds its own, e.g. --schedule), then every key of `describe(config)`, parsed from the
/// command line and the scene file. Fills config.helpText when --help is asked, and validates the
/// configuration otherwise. @throws InputError naming the key
template <class Config, class Describe, class Validate>
Config parseProgram(int argc, const char* const argv[], const char* program, const char* usage, Describe describe,
                    Validate validate, const std::function<void(boost::program_options::options_description&, Config&)>& extra = {})
{
    namespace po = boost::program_options;
    Config config;
    po::options_description scene = describe(config);
    po::options_description cli("command line only");
    cli.add_options()("help,h", po::bool_switch(&config.help), "print this help")(
        "version", po::bool_switch(&config.version), "print the code version (as written into every output file)");
    if (extra) extra(cli, config);
    cli.add_options()("scene", po::value(&config.scene), "scene file (INI) with any of the keys below")(
        "out", po::value(&config.out), "HDF5 output file")(
        "resume", po::bool_switch(&config.resume), "continue --out from its checkpoint");
    parseCommandLineAndScene(argc, argv, cli, scene, program);
    if (config.help) {
        Config defaults;
        config.helpText = helpPage(std::string(program) + " " + usage, cli, describe(defaults));
    }
    if (!config.help && !config.version) validate(config);
    return config;
}

/// (key, unit) of every key of the description, in its order, from the table ("1" for
/// dimensionless); a key missing from the table is a programming error (std::logic_error).
inline std::vector<std::pair<std::string, std::string>> keyUnits(const boost::program_options::options_description& description,
                                                                 const std::vector<KeySpec>& table)
{
    std::vector<std::pair<std::string, std::string>> out;
    for (const auto& option : description.options()) {
        const KeySpec& k = keyOf(table, option->long_name());
        out.emplace_back(k.name, *k.unit ? k.unit : "1");
    }
    return out;
}

} // namespace core::run
