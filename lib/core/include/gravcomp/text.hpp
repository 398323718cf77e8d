#pragma once
// Text that comes from outside the program: files read whole with a size cap, and strings made safe
// for JSON and for one-line messages. One helper per job, used by every layer and app. The standard
// library only.

#include <cstddef>
#include <fstream>
#include <string>

namespace gravcomp {

/// Opens `path` for reading as an untrusted text source. Refuses a directory, a pipe or a socket
/// (opening a named pipe nobody writes to would wait forever) and a file that cannot be opened.
/// Devices open, so read them with a bound. Throws gravcomp::Error, one line: "WHAT 'PATH' ...".
std::ifstream openTextFile(const std::string& path, const std::string& what);

/// The whole file at `path`, read in blocks and counted as read (a device or a growing file has
/// no useful size): at most `max_bytes`, and no NUL byte (a text file has none; /dev/zero is
/// refused at its first block). Memory stays within `max_bytes` and one block. Refusals as
/// openTextFile(); throws gravcomp::Error, one line naming `what`, the file and the fault.
std::string readTextFile(const std::string& path, std::size_t max_bytes, const std::string& what);

/// A JSON string literal of `text`, quotes included: quotes, backslashes and control characters
/// escaped, each byte that does not start well-formed UTF-8 (overlong, truncated, surrogate,
/// beyond U+10FFFF) replaced by U+FFFD, valid UTF-8 kept as it is. The output always parses.
std::string jsonString(const std::string& text);

/// `text` for a message or a report, on one line and valid UTF-8: a newline as \n, a tab as \t,
/// other control characters (C0, DEL, C1) and bytes that are not UTF-8 as \xNN per byte, the rest
/// as it is (a backslash too, so already escaped text passes unchanged). At most the first
/// `max_bytes` of `text` (whole characters), then "..." if anything was cut.
std::string printable(const std::string& text, std::size_t max_bytes = std::string::npos);

/// An error message on one line: each run of spaces, tabs and line ends becomes one space, the
/// ends trimmed, then printable().
std::string oneLine(const std::string& message);

/// printf onto the end of `out` (reports and summaries made a line at a time). Throws nothing but
/// bad_alloc; a format error appends nothing.
#if defined(__GNUC__)
__attribute__((format(printf, 2, 3)))
#endif
void appendf(std::string& out, const char* format, ...);

}  // namespace gravcomp
