// gravcomp/text.hpp against hand-written expected strings: JSON strings and printable() on valid
// UTF-8 and on each way bytes fail to be UTF-8 (RFC 3629), oneLine(), and the bounded reader on
// a small file, an oversize one, a NUL byte, /dev/zero, a directory and a named pipe.

#include <sys/stat.h>

#include <chrono>
#include <fstream>
#include <future>
#include <string>
#include <thread>

#include <gtest/gtest.h>

#include "gravcomp/text.hpp"
#include "gravcomp/types.hpp"

namespace {

using gravcomp::jsonString;
using gravcomp::oneLine;
using gravcomp::printable;

TEST(JsonString, AsciiQuotesBackslashesAndControlCharacters) {
  EXPECT_EQ(jsonString(""), "\"\"");
  EXPECT_EQ(jsonString("shoulder"), "\"shoulder\"");
  EXPECT_EQ(jsonString("a\"b\\c/d"), "\"a\\\"b\\\\c/d\"");
  EXPECT_EQ(jsonString("\t\n\r\x01\x1f\x7f"), "\"\\u0009\\u000a\\u000d\\u0001\\u001f\\u007f\"");
  EXPECT_EQ(jsonString(std::string("a\0b", 3)), "\"a\\u0000b\"");
}

TEST(JsonString, ValidUtf8PassesAsItIs) {
  EXPECT_EQ(jsonString("\xc3\xa9"), "\"\xc3\xa9\"");                    // é, two bytes
  EXPECT_EQ(jsonString("\xe2\x82\xac"), "\"\xe2\x82\xac\"");            // €, three bytes
  EXPECT_EQ(jsonString("\xf0\x9d\x84\x9e"), "\"\xf0\x9d\x84\x9e\"");    // U+1D11E, four bytes
  EXPECT_EQ(jsonString("\xed\x9f\xbf"), "\"\xed\x9f\xbf\"");            // U+D7FF, the last before the surrogates
  EXPECT_EQ(jsonString("\xf4\x8f\xbf\xbf"), "\"\xf4\x8f\xbf\xbf\"");    // U+10FFFF, the last code point
  EXPECT_EQ(jsonString("\xc2\x80\xc2\xa0"), "\"\xc2\x80\xc2\xa0\"");    // U+0080 and a no-break space
}

TEST(JsonString, EachByteThatIsNotUtf8BecomesOneReplacementCharacter) {
  const std::string r = "\\ufffd";
  EXPECT_EQ(jsonString("\xe9"), "\"" + r + "\"");                           // Latin-1 é
  EXPECT_EQ(jsonString("\x80"), "\"" + r + "\"");                           // a lone continuation byte
  EXPECT_EQ(jsonString("\xff\xfe"), "\"" + r + r + "\"");                   // never in UTF-8
  EXPECT_EQ(jsonString("\xc0\xaf"), "\"" + r + r + "\"");                   // overlong '/'
  EXPECT_EQ(jsonString("\xc1\xbf"), "\"" + r + r + "\"");                   // overlong U+007F
  EXPECT_EQ(jsonString("\xe0\x80\xaf"), "\"" + r + r + r + "\"");           // overlong, three bytes
  EXPECT_EQ(jsonString("\xf0\x80\x80\xaf"), "\"" + r + r + r + r + "\"");   // overlong, four bytes
  EXPECT_EQ(jsonString("\xed\xa0\x80"), "\"" + r + r + r + "\"");           // U+D800, a surrogate
  EXPECT_EQ(jsonString("\xed\xbf\xbf"), "\"" + r + r + r + "\"");           // U+DFFF
  EXPECT_EQ(jsonString("\xf4\x90\x80\x80"), "\"" + r + r + r + r + "\"");   // U+110000, beyond Unicode
  EXPECT_EQ(jsonString("a\xe2\x82"), "\"a" + r + r + "\"");                 // truncated at the end
  EXPECT_EQ(jsonString("\xe2\x82x\xc3"), "\"" + r + r + "x" + r + "\"");    // truncated before an ASCII byte
  EXPECT_EQ(jsonString("\xe9\xc3\xa9"), "\"" + r + "\xc3\xa9\"");           // the next sequence is kept
}

TEST(Printable, ControlCharactersAreEscapedAndTheRestKept) {
  EXPECT_EQ(printable("j1"), "j1");
  EXPECT_EQ(printable("a\nb\tc"), "a\\nb\\tc");
  EXPECT_EQ(printable("\x1b[31mred\r"), "\\x1b[31mred\\x0d");
  EXPECT_EQ(printable(std::string("\0\x7f", 2)), "\\x00\\x7f");
  EXPECT_EQ(printable("\xc2\x9b" "2J"), "\\xc2\\x9b2J");  // U+009B, a C1 control a terminal obeys
  EXPECT_EQ(printable("gelenk_\xc3\xa9 \xe2\x82\xac \xc2\xa0"), "gelenk_\xc3\xa9 \xe2\x82\xac \xc2\xa0");
  EXPECT_EQ(printable("a\\nb"), "a\\nb");  // already escaped text passes unchanged
}

TEST(Printable, BytesThatAreNotUtf8AreEscapedOneByOne) {
  EXPECT_EQ(printable("gelenk_\xe9"), "gelenk_\\xe9");
  EXPECT_EQ(printable("\xc0\xaf"), "\\xc0\\xaf");
  EXPECT_EQ(printable("\xed\xa0\x80"), "\\xed\\xa0\\x80");
  EXPECT_EQ(printable("x\xf0\x9d\x84"), "x\\xf0\\x9d\\x84");
}

TEST(Printable, CutsAfterWholeCharactersAndSaysSo) {
  EXPECT_EQ(printable("abcdef", 3), "abc...");
  EXPECT_EQ(printable("abc", 3), "abc");
  EXPECT_EQ(printable("a\xc3\xa9", 2), "a\xc3\xa9");       // the character that starts inside the limit is whole
  EXPECT_EQ(printable("a\xc3\xa9z", 2), "a\xc3\xa9...");
  EXPECT_EQ(printable("\n\n\n", 2), "\\n\\n...");
}

TEST(OneLine, RunsOfSpacesAndLineEndsBecomeOneSpace) {
  EXPECT_EQ(oneLine("  first\n\n  second\r\n\tthird  \n"), "first second third");
  EXPECT_EQ(oneLine("Simbody:\n  bad inertia\x07"), "Simbody: bad inertia\\x07");
  EXPECT_EQ(oneLine(""), "");
}

// ---- the bounded reader -------------------------------------------------------------------------

std::string tempPath(const std::string& name) { return ::testing::TempDir() + "/" + name; }

std::string writeBytes(const std::string& name, const std::string& bytes) {
  const std::string path = tempPath(name);
  std::ofstream(path, std::ios::binary) << bytes;
  return path;
}

// The message readTextFile throws, or "" when it reads; on another thread, so that a read that
// blocks (a pipe nobody writes to) fails the test after 20 s instead of stalling the suite.
std::string readError(const std::string& path, std::size_t max_bytes) {
  auto outcome = std::make_shared<std::promise<std::string>>();
  std::future<std::string> message = outcome->get_future();
  std::thread([outcome, path, max_bytes] {
    try {
      gravcomp::readTextFile(path, max_bytes, "test file");
      outcome->set_value("");
    } catch (const gravcomp::Error& e) {
      outcome->set_value(e.what());
    } catch (...) {
      outcome->set_value("an exception that is not a gravcomp::Error");
    }
  }).detach();
  if (message.wait_for(std::chrono::seconds(20)) != std::future_status::ready) return "still reading after 20 s";
  return message.get();
}

TEST(ReadTextFile, ReadsASmallFileWhole) {
  const std::string text = "<robot name=\"r\">\n  <link name=\"\xc3\xa9\"/>\r\n</robot>";
  EXPECT_EQ(gravcomp::readTextFile(writeBytes("small.txt", text), 1024, "test file"), text);
  EXPECT_EQ(gravcomp::readTextFile(writeBytes("empty.txt", ""), 1024, "test file"), "");
}

TEST(ReadTextFile, TheCapCountsTheBytesRead) {
  const std::string block(100000, 'x');  // more than one read block
  const std::string path = writeBytes("exact.txt", block);
  EXPECT_EQ(gravcomp::readTextFile(path, 100000, "test file").size(), 100000u);
  EXPECT_EQ(readError(path, 99999), "test file '" + path + "' is larger than 99999 bytes: not read");
  EXPECT_EQ(readError(writeBytes("large.txt", std::string(std::size_t(3) << 20, 'y')), std::size_t(2) << 20),
            "test file '" + tempPath("large.txt") + "' is larger than 2 MiB: not read");
}

TEST(ReadTextFile, ANulByteIsRefusedWithItsOffset) {
  const std::string path = writeBytes("nul.txt", std::string(70000, 'a') + std::string("\0b", 2));
  EXPECT_EQ(readError(path, 1 << 20), "test file '" + path + "' holds a NUL byte at offset 70000: not a text file");
  EXPECT_EQ(readError("/dev/zero", std::size_t(1) << 30), "test file '/dev/zero' holds a NUL byte at offset 0: not a text file");
}

TEST(ReadTextFile, DirectoriesPipesAndMissingFilesAreRefusedInOneLine) {
  const std::string dir = tempPath("a_directory");
  mkdir(dir.c_str(), 0700);
  EXPECT_EQ(readError(dir, 1024), "test file '" + dir + "' is a directory, not a file");
  const std::string fifo = tempPath("a_fifo");
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_EQ(readError(fifo, 1024), "test file '" + fifo + "' is a pipe or a socket, not a file (write it to a file first)");
  const std::string missing = tempPath("missing\nname.txt");
  EXPECT_EQ(readError(missing, 1024), "test file '" + tempPath("missing\\nname.txt") + "' cannot be read (missing file or no permission)");
}

TEST(OpenTextFile, OpensAFileAndRefusesADirectory) {
  std::ifstream in = gravcomp::openTextFile(writeBytes("open.txt", "line\n"), "test file");
  std::string line;
  EXPECT_TRUE(std::getline(in, line));
  EXPECT_EQ(line, "line");
  EXPECT_THROW(gravcomp::openTextFile(::testing::TempDir(), "test file"), gravcomp::Error);
}

TEST(Appendf, AppendsWhatPrintfWritesHoweverLong) {
  std::string out = "start ";
  gravcomp::appendf(out, "%d %.3f %s", 42, 0.5, std::string(5000, 'z').c_str());
  EXPECT_EQ(out, "start 42 0.500 " + std::string(5000, 'z'));
  gravcomp::appendf(out, "%s", "");
  EXPECT_EQ(out, "start 42 0.500 " + std::string(5000, 'z'));
}

}  // namespace

