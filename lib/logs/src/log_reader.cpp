#include "gravcomp/logs/log_reader.hpp"

#include <sys/stat.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace gravcomp::logs {
namespace {

std::uint32_t be32(const unsigned char* p) {
  return (std::uint32_t{p[0]} << 24) | (std::uint32_t{p[1]} << 16) | (std::uint32_t{p[2]} << 8) | p[3];
}

std::int64_t be64(const unsigned char* p) { return static_cast<std::int64_t>((std::uint64_t{be32(p)} << 32) | be32(p + 4)); }

}  // namespace

LogReader::LogReader(const std::string& path) : log_(lcm_eventlog_create(path.c_str(), "r")) {
  struct stat st {};
  if (log_ && fstat(fileno(log_->f), &st) == 0) size_ = st.st_size;
}

LogReader::~LogReader() {
  if (log_) lcm_eventlog_destroy(log_);
}

bool LogReader::next(Event& ev, std::vector<std::string>& problems, std::string& truncated_end) {
  if (ev.e) {
    lcm_eventlog_free_event(ev.e);
    ev.e = nullptr;
  }
  for (;;) {
    const off_t pos = ftello(log_->f);
    if (pos >= size_) return false;
    unsigned char h[HEADER_BYTES];
    const std::size_t got = std::fread(h, 1, sizeof h, log_->f);
    if (got < sizeof h) {
      // A logger stopped mid-write leaves the start of a header, which starts with the magic word.
      const unsigned char magic[4] = {LOG_MAGIC >> 24, (LOG_MAGIC >> 16) & 0xff, (LOG_MAGIC >> 8) & 0xff, LOG_MAGIC & 0xff};
      if (std::memcmp(h, magic, std::min<std::size_t>(got, 4)) == 0)
        truncated_end = "offset " + std::to_string(pos) + ": the last " + std::to_string(got) +
                        " bytes are the start of an event header";
      else
        problems.push_back("offset " + std::to_string(pos) + ": " + std::to_string(got) +
                           " trailing bytes that are not an event");
      return false;
    }
    if (be32(h) != LOG_MAGIC) {
      const off_t resume = findMagic(pos + 1);
      problems.push_back("offset " + std::to_string(pos) + ": " +
                         std::to_string((resume < 0 ? size_ : resume) - pos) + " bytes that are not an event");
      if (resume < 0) return false;
      fseeko(log_->f, resume, SEEK_SET);
      continue;
    }
    const auto channelLen = static_cast<std::int32_t>(be32(h + 20));
    const auto dataLen = static_cast<std::int32_t>(be32(h + 24));
    const bool sane = channelLen > 0 && channelLen < 1000 && dataLen >= 0;
    if (sane && pos + HEADER_BYTES + channelLen + dataLen > size_) {
      truncated_end = "offset " + std::to_string(pos) + ": the last event needs " +
                      std::to_string(HEADER_BYTES + channelLen + dataLen) + " bytes, " + std::to_string(size_ - pos) +
                      " are there";
      return false;
    }
    if (!sane) {
      problems.push_back("offset " + std::to_string(pos) + ": event header with channel length " +
                         std::to_string(channelLen) + " and data length " + std::to_string(dataLen) +
                         " does not fit the file (truncated or corrupt); stopped reading");
      return false;
    }
    const off_t end = pos + HEADER_BYTES + channelLen + dataLen;
    fseeko(log_->f, pos, SEEK_SET);
    ev.e = lcm_eventlog_read_next_event(log_);
    if (!ev.e) {
      // LCM 1.3.1's reader also insists that another event's magic word (or the end of the file)
      // follows; the framing checked above is sound, so read this one by hand and go on.
      problems.push_back("offset " + std::to_string(pos) +
                         ": LCM's reader refuses this event (it is followed neither by an event nor "
                         "by the end of the file)");
      ev.e = readByHand(h, pos, channelLen, dataLen);
      if (!ev.e) {
        problems.push_back("offset " + std::to_string(pos) + ": cannot read the event; stopped reading");
        return false;
      }
    }
    fseeko(log_->f, end, SEEK_SET);  // LCM's reader looks 4 bytes ahead
    return true;
  }
}

// The event at `pos`, allocated as LCM's reader does (lcm_eventlog_free_event frees it).
lcm_eventlog_event_t* LogReader::readByHand(const unsigned char* h, off_t pos, std::int32_t channelLen, std::int32_t dataLen) {
  auto* e = static_cast<lcm_eventlog_event_t*>(std::calloc(1, sizeof(lcm_eventlog_event_t)));
  if (!e) return nullptr;
  e->eventnum = be64(h + 4);
  e->timestamp = be64(h + 12);
  e->channellen = channelLen;
  e->datalen = dataLen;
  e->channel = static_cast<char*>(std::calloc(1, static_cast<std::size_t>(channelLen) + 1));
  e->data = std::calloc(1, static_cast<std::size_t>(dataLen) + 1);
  fseeko(log_->f, pos + HEADER_BYTES, SEEK_SET);
  if (!e->channel || !e->data ||
      std::fread(e->channel, 1, static_cast<std::size_t>(channelLen), log_->f) != static_cast<std::size_t>(channelLen) ||
      std::fread(e->data, 1, static_cast<std::size_t>(dataLen), log_->f) != static_cast<std::size_t>(dataLen)) {
    lcm_eventlog_free_event(e);
    return nullptr;
  }
  return e;
}

off_t LogReader::findMagic(off_t from) {
  fseeko(log_->f, from, SEEK_SET);
  std::uint32_t w = 0;
  off_t at = from;
  for (int c; (c = std::fgetc(log_->f)) != EOF; ++at) {
    w = (w << 8) | static_cast<std::uint32_t>(c);
    if (at - from >= 3 && w == LOG_MAGIC) return at - 3;
  }
  return -1;
}

}  // namespace gravcomp::logs
