#pragma once
// An LCM event log, read with LCM's eventlog API plus the framing checks its reader glosses over.

#include <lcm/eventlog.h>

#include <sys/types.h>

#include <cstdint>
#include <string>
#include <vector>

namespace gravcomp::logs {

constexpr std::uint32_t LOG_MAGIC = 0xEDA1DA01u;  // lcm/eventlog.c
constexpr int HEADER_BYTES = 4 + 8 + 8 + 4 + 4;    // magic, event number, timestamp, lengths

/// Reads the events with LCM's eventlog API, and checks the framing LCM's reader glosses over:
/// every event must start where the previous one ended (LCM silently skips garbage up to the next
/// magic word) and the file must end with a whole event (LCM silently drops a truncated one).
/// Throws nothing: a file that cannot be opened gives ok() false.
class LogReader {
 public:
  explicit LogReader(const std::string& path);
  ~LogReader();
  LogReader(const LogReader&) = delete;
  LogReader& operator=(const LogReader&) = delete;
  /// Whether the file could be opened (errno says why not).
  bool ok() const { return log_ != nullptr; }

  /// One event, freed with it.
  struct Event {
    lcm_eventlog_event_t* e = nullptr;
    Event() = default;
    Event(const Event&) = delete;
    Event& operator=(const Event&) = delete;
    ~Event() {
      if (e) lcm_eventlog_free_event(e);
    }
  };

  /// Next event, or false at the end. Framing problems land in `problems`; a partial last event
  /// (what a logger stopped mid-write leaves) lands in `truncated_end` instead.
  bool next(Event& ev, std::vector<std::string>& problems, std::string& truncated_end);

 private:
  lcm_eventlog_event_t* readByHand(const unsigned char* h, off_t pos, std::int32_t channelLen, std::int32_t dataLen);
  off_t findMagic(off_t from);

  lcm_eventlog_t* log_;
  off_t size_ = 0;
};

}  // namespace gravcomp::logs
