// The one log every layer writes to; the application may redirect it.
#pragma once

#include <functional>
#include <string_view>

namespace facet {

enum class LogLevel { Debug, Info, Warning, Error };

using LogSink = std::function<void(LogLevel, std::string_view message)>;

// Replaces the sink (the default prints warnings and errors to stderr). Returns the previous sink.
LogSink setLogSink(LogSink sink);
// Messages below this level are dropped before reaching the sink. FACET_LOG_LEVEL=debug|info|warning|error
// sets the initial value (default: info).
void setLogLevel(LogLevel level);
LogLevel logLevel();

void log(LogLevel level, std::string_view message);

} // namespace facet
