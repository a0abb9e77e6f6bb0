// A program's command line, the same way in every Facet program: CLI11 underneath, `--help` listing each
// option with its default, values checked by Facet's own parsers (so a bad one is an error naming the
// option), and an unknown option, a missing value or a bad one printing the error and the help to stderr and
// exiting 2.
#pragma once

#include "facet/backend.hpp"

#include <CLI/CLI.hpp>
#include <cstdint>
#include <functional>
#include <string>

namespace facet::samples {

class CommandLine {
public:
    CommandLine(std::string program, const std::string& description);

    // An option taking a value that `parse` turns into `target` (or throws Error naming the option);
    // `shownDefault` is what --help prints as the default, `valueName` how it names the value.
    template <class T>
    CLI::Option* value(const std::string& name, T& target, const std::string& valueName,
                       const std::string& help, std::function<T(const std::string&)> parse,
                       const std::string& shownDefault) {
        CLI::Option* option = app_.add_option_function<std::string>(
            name, [&target, parse = std::move(parse)](const std::string& text) { target = parse(text); },
            help);
        option->type_name(valueName);
        if (!shownDefault.empty()) option->default_str(shownDefault);
        return option;
    }
    CLI::Option* flag(const std::string& name, bool& target, const std::string& help);
    // on|off.
    CLI::Option* onOff(const std::string& name, bool& target, const std::string& help);
    // A whole number (0 and up).
    CLI::Option* count(const std::string& name, uint32_t& target, const std::string& help);
    CLI::Option* count(const std::string& name, int& target, const std::string& help);
    // A finite number.
    CLI::Option* real(const std::string& name, double& target, const std::string& help);
    CLI::Option* real(const std::string& name, float& target, const std::string& help);
    CLI::Option* text(const std::string& name, std::string& target, const std::string& valueName,
                      const std::string& help);
    // --backend opengl|vulkan.
    CLI::Option* backend(Backend& target);
    // --size WIDTHxHEIGHT.
    CLI::Option* size(uint32_t& width, uint32_t& height, const std::string& help);

    CLI::App& app() { return app_; }
    // Parses argv; --help prints the help and exits 0; an error prints it and the help and exits 2.
    void parse(int argc, char** argv);

private:
    std::string program_;
    CLI::App app_;
};

} // namespace facet::samples
