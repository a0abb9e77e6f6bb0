#include "command_line.hpp"

#include "facet/error.hpp"
#include "sample_support.hpp"

#include <cstdio>
#include <cstdlib>
#include <limits>
#include <sstream>

namespace facet::samples {

namespace {

std::string shown(double value) {
    std::ostringstream text;
    text << value;
    return text.str();
}

} // namespace

CommandLine::CommandLine(std::string program, const std::string& description)
    : program_(std::move(program)), app_(description, program_) {
    app_.get_formatter()->column_width(34);
}

CLI::Option* CommandLine::flag(const std::string& name, bool& target, const std::string& help) {
    return app_.add_flag(name, target, help);
}

CLI::Option* CommandLine::onOff(const std::string& name, bool& target, const std::string& help) {
    return value<bool>(
        name, target, "on|off", help,
        [name](const std::string& text) {
            if (text != "on" && text != "off")
                fail(ErrorCode::InvalidArgument, name + " takes on or off, not '" + text + "'");
            return text == "on";
        },
        target ? "on" : "off");
}

CLI::Option* CommandLine::count(const std::string& name, uint32_t& target, const std::string& help) {
    return value<uint32_t>(
        name, target, "N", help, [name](const std::string& text) { return parseCount(name, text); },
        std::to_string(target));
}

CLI::Option* CommandLine::count(const std::string& name, int& target, const std::string& help) {
    return value<int>(
        name, target, "N", help,
        [name](const std::string& text) {
            const uint32_t count = parseCount(name, text);
            if (count > uint32_t(std::numeric_limits<int>::max()))
                fail(ErrorCode::InvalidArgument, name + " " + text + " is too large");
            return static_cast<int>(count);
        },
        std::to_string(target));
}

CLI::Option* CommandLine::real(const std::string& name, double& target, const std::string& help) {
    return value<double>(
        name, target, "X", help, [name](const std::string& text) { return parseReal(name, text); },
        shown(target));
}

CLI::Option* CommandLine::real(const std::string& name, float& target, const std::string& help) {
    return value<float>(
        name, target, "X", help,
        [name](const std::string& text) { return static_cast<float>(parseReal(name, text)); }, shown(target));
}

CLI::Option* CommandLine::text(const std::string& name, std::string& target, const std::string& valueName,
                               const std::string& help) {
    return value<std::string>(
        name, target, valueName, help, [](const std::string& text) { return text; }, target);
}

CLI::Option* CommandLine::backend(Backend& target) {
    return value<Backend>(
        "--backend", target, "opengl|vulkan", "the graphics API",
        [](const std::string& text) { return parseBackend(text); }, toString(target));
}

CLI::Option* CommandLine::size(uint32_t& width, uint32_t& height, const std::string& help) {
    return app_
        .add_option_function<std::string>(
            "--size",
            [&width, &height](const std::string& text) {
                const Size size = parseSize(text);
                width = size.width;
                height = size.height;
            },
            help)
        ->type_name("WxH")
        ->default_str(std::to_string(width) + "x" + std::to_string(height));
}

void CommandLine::parse(int argc, char** argv) {
    auto refuse = [&](const std::string& message) {
        std::fprintf(stderr, "%s: %s\n\n%s", program_.c_str(), message.c_str(), app_.help().c_str());
        std::exit(2);
    };
    try {
        app_.parse(argc, argv);
    } catch (const CLI::CallForHelp&) {
        std::printf("%s", app_.help().c_str());
        std::exit(0);
    } catch (const CLI::ParseError& e) {
        refuse(e.what());
    } catch (const Error& e) {
        refuse(e.what());
    }
}

} // namespace facet::samples
