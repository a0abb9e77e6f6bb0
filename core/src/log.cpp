#include "facet/log.hpp"

#include <cstdio>
#include <cstdlib>
#include <mutex>
#include <string>

namespace facet {
namespace {

const char* levelName(LogLevel level) {
    switch (level) {
    case LogLevel::Debug:
        return "debug";
    case LogLevel::Info:
        return "info";
    case LogLevel::Warning:
        return "warning";
    case LogLevel::Error:
        return "error";
    }
    return "?";
}

LogLevel initialLevel() {
    const char* env = std::getenv("FACET_LOG_LEVEL");
    if (!env) return LogLevel::Info;
    std::string value(env);
    if (value == "debug") return LogLevel::Debug;
    if (value == "warning") return LogLevel::Warning;
    if (value == "error") return LogLevel::Error;
    return LogLevel::Info;
}

void printToStderr(LogLevel level, std::string_view message) {
    std::fprintf(stderr, "facet %s: %.*s\n", levelName(level), static_cast<int>(message.size()),
                 message.data());
}

struct LogState {
    std::mutex mutex;
    LogSink sink = printToStderr;
    LogLevel level = initialLevel();
};

LogState& state() {
    static LogState s;
    return s;
}

} // namespace

LogSink setLogSink(LogSink sink) {
    std::lock_guard lock(state().mutex);
    LogSink previous = std::move(state().sink);
    state().sink = sink ? std::move(sink) : LogSink(printToStderr);
    return previous;
}

void setLogLevel(LogLevel level) {
    std::lock_guard lock(state().mutex);
    state().level = level;
}

LogLevel logLevel() {
    std::lock_guard lock(state().mutex);
    return state().level;
}

void log(LogLevel level, std::string_view message) {
    std::lock_guard lock(state().mutex);
    if (level < state().level) return;
    state().sink(level, message);
}

} // namespace facet
