// The bad-input corpus (tests/bad_inputs/cases.txt) through the CLI, as a user meets it: every
// malformed model, experiment, study and CASPR file ends in exit status 2 and one error line that
// names the file (and line and key where the file has them) and says what is wrong, with no crash,
// no std::terminate, no sanitizer report and no output left behind.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "support/files_and_cli.hpp"
#include "trispace/io/urdf.hpp"

namespace trispace {
namespace {

namespace fs = std::filesystem;

struct BadInput {
  std::string file;     // relative to tests/bad_inputs, or "-"
  std::string command;  // with placeholders
  std::string expected;
  int lineNumber = 0;
};

std::string trim(const std::string& s) {
  const size_t a = s.find_first_not_of(' ');
  const size_t b = s.find_last_not_of(' ');
  return a == std::string::npos ? "" : s.substr(a, b - a + 1);
}

std::vector<BadInput> readCases() {
  const std::string path = std::string(TRISPACE_TEST_DIR) + "/bad_inputs/cases.txt";
  std::ifstream in(path);
  std::vector<BadInput> cases;
  int number = 0;
  for (std::string line; std::getline(in, line);) {
    ++number;
    if (line.empty() || line[0] == '#') continue;
    const size_t a = line.find(" | ");
    const size_t b = line.find(" | ", a + 3);
    if (a == std::string::npos || b == std::string::npos) {
      ADD_FAILURE() << path << ":" << number << ": expected 'file | command | message'";
      continue;
    }
    cases.push_back({trim(line.substr(0, a)), trim(line.substr(a + 3, b - a - 3)), trim(line.substr(b + 3)), number});
  }
  return cases;
}

void replaceAll(std::string& s, const std::string& from, const std::string& to) {
  for (size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size())) s.replace(at, from.size(), to);
}

std::vector<std::string> splitWords(const std::string& s) {
  std::istringstream in(s);
  std::vector<std::string> words;
  for (std::string w; in >> w;) words.push_back(w);
  return words;
}

TEST(BadInputs, EveryCaseFailsWithOneClearMessage) {
  const std::vector<BadInput> cases = readCases();
  ASSERT_GE(cases.size(), 60u) << "the corpus promises at least 60 malformed inputs";
  const std::string corpus = std::string(TRISPACE_TEST_DIR) + "/bad_inputs/";
  const std::string scratch = test::scratchDir("bad_inputs");
  const std::string dir = scratch + "/a_directory.yaml";
  fs::create_directories(dir);
  const std::string unreadable = scratch + "/unreadable.yaml";
  test::writeFile(unreadable, "name: x\n");
  fs::permissions(unreadable, fs::perms::none);
  const bool root = geteuid() == 0;  // root reads a file whatever its permissions say
  // The memory refusal is judged against 16 GiB, whatever this machine has free.
  setenv("TRISPACE_MEMORY_LIMIT_MB", "16384", 1);

  for (const BadInput& c : cases) {
    if (root && c.command.find("{unreadable}") != std::string::npos) {
      std::cout << "[ SKIPPED  ] " << c.command << ": running as root, which reads unreadable files\n";
      continue;
    }
    if (!urdfReaderAvailable() && c.command.rfind("convert urdf", 0) == 0) {
      std::cout << "[ SKIPPED  ] " << c.command << ": this build reads no URDF (no liburdfdom)\n";
      continue;
    }
    SCOPED_TRACE("cases.txt:" + std::to_string(c.lineNumber) + ": " + c.file + " | " + c.command);
    const std::string out = scratch + "/out";
    fs::remove_all(out);
    std::string command = c.command;
    replaceAll(command, "{file}", corpus + c.file);
    replaceAll(command, "{out}", out);
    replaceAll(command, "{fixture}", std::string(TRISPACE_TEST_DIR) + "/fixtures/caspr/allkinds");
    replaceAll(command, "{urdf}", std::string(TRISPACE_TEST_DIR) + "/fixtures/urdf");
    replaceAll(command, "{dir}", dir);
    replaceAll(command, "{missing}", scratch + "/no_such_model.yaml");
    replaceAll(command, "{unreadable}", unreadable);
    const test::CliResult r = test::runCli(splitWords(command), scratch);

    EXPECT_EQ(r.exitCode, 2) << "stderr: " << r.err;
    EXPECT_FALSE(fs::exists(out)) << "partial output left at " << out;
    EXPECT_EQ(r.out, "") << "nothing goes to standard output when the input is refused";
    // One line, ours: "trispace: FILE[:LINE:COLUMN: KEY]: what is wrong".
    ASSERT_FALSE(r.err.empty());
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "more than one line: " << r.err;
    EXPECT_EQ(r.err.rfind("trispace: ", 0), 0u) << r.err;
    for (const char* bad : {"terminate called", "unexpected error", "Sanitizer", "runtime error", "Aborted"})
      EXPECT_EQ(r.err.find(bad), std::string::npos) << r.err;
    // The case file is named, unless the error lies in a file it refers to: the expected text
    // then starts with that file's name.
    // ("model/-" names no file: its filename "-" was looked for, and found in any path with a dash.)
    const std::string name = fs::path(c.file).filename().string();
    const std::string named = name == "-" ? "" : name;
    const std::string leading = c.expected.substr(0, c.expected.find(':'));
    const bool refersElsewhere = leading != named && (leading.ends_with(".yaml") || leading.ends_with(".xml"));
    if (!named.empty() && !refersElsewhere)
      EXPECT_NE(r.err.find(named), std::string::npos) << "the message must name the file: " << r.err;
    EXPECT_FALSE(c.expected.empty()) << "the case must say which error it gives; got: " << r.err;
    EXPECT_NE(r.err.find(c.expected), std::string::npos) << "expected '" << c.expected << "' in: " << r.err;
  }
  fs::permissions(unreadable, fs::perms::owner_all);
}

}  // namespace
}  // namespace trispace
