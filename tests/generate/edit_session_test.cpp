// Faults of an editing session: a full disk, a journal that does not match its base or its
// scene, an empty or duplicated journal, text that is not UTF-8, counts past the limits. Each
// ends with a clear message and nothing lost: the scene file, the journal and the session in
// memory agree afterwards. Uses the real KB (real_kb.h).
#include <fcntl.h>
#include <gtest/gtest.h>
#include <pty.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "generate/count_limits.h"
#include "generate/editor_session.h"
#include "generate/journal.h"
#include "generate/real_kb.h"
#include "generate/scene_json.h"
#include "kb/kb_fixture.h"

namespace {

namespace fs = std::filesystem;
using generate::EditSession;
using generate::Scene;
using kbtest::generated;
using kbtest::realKb;

std::string fileText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// A scene file with a desk and a lamp in a fresh folder, and sessions opened on it.
class SessionFaults : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!realKb().kb) GTEST_SKIP() << "SKIPPED: " << realKb().why_not;
    scene_path_ = (dir_.path() / "scene.json").string();
    ASSERT_TRUE(
        generate::writeSceneFile(generated("There is a desk with a lamp."), scene_path_).ok());
    options_.glb = false;
  }
  kb::Result<std::unique_ptr<EditSession>> open(std::vector<std::string>* notes = nullptr) {
    return EditSession::open(scene_path_, *realKb().kb, *realKb().parser, options_, notes);
  }
  std::unique_ptr<EditSession> openOrFail() {
    auto session = open();
    EXPECT_TRUE(session.ok()) << session.error().message;
    return session ? std::move(session).value() : nullptr;
  }
  std::string journal() const { return generate::journalPath(scene_path_); }
  std::string base() const { return generate::journalBasePath(scene_path_); }

  kbtest::TempDir dir_;
  std::string scene_path_;
  generate::SessionOptions options_;
};

// Files may grow to `bytes` at most while alive: a disk that is full for anything bigger.
class FileSizeLimit {
 public:
  explicit FileSizeLimit(rlim_t bytes) {
    getrlimit(RLIMIT_FSIZE, &saved_);
    old_handler_ = signal(SIGXFSZ, SIG_IGN);
    rlimit limit = saved_;
    limit.rlim_cur = bytes;
    setrlimit(RLIMIT_FSIZE, &limit);
  }
  ~FileSizeLimit() {
    setrlimit(RLIMIT_FSIZE, &saved_);
    signal(SIGXFSZ, old_handler_);
  }

 private:
  rlimit saved_{};
  sighandler_t old_handler_;
};

TEST_F(SessionFaults, AFullDiskDuringAnEditLeavesNoTraceOfTheCommand) {
  options_.glb = true;  // the GLB is far bigger than a journal line
  auto session = openOrFail();
  ASSERT_TRUE(session);
  const std::string scene_before = fileText(scene_path_), journal_before = fileText(journal());
  {
    FileSizeLimit full(4096);
    auto step = session->apply("add a plant");
    ASSERT_FALSE(step.ok()) << "the command was acknowledged on a full disk";
    EXPECT_NE(step.error().message.find("nothing changed"), std::string::npos)
        << step.error().message;
  }
  EXPECT_EQ(fileText(scene_path_), scene_before);
  EXPECT_EQ(fileText(journal()), journal_before) << "a command that was not done is in the journal";
  EXPECT_TRUE(session->editor().history().empty());
  // The session goes on, and a reopened one holds exactly the commands acknowledged.
  ASSERT_TRUE(session->apply("add a plant").ok());
  const std::string after = generate::sceneToJson(session->editor().scene());
  session.reset();
  std::vector<std::string> notes;
  auto reopened = open(&notes);
  ASSERT_TRUE(reopened.ok()) << reopened.error().message;
  EXPECT_EQ((*reopened)->editor().history().size(), 1u);
  EXPECT_EQ(generate::sceneToJson((*reopened)->editor().scene()), after);
}

TEST_F(SessionFaults, AFailedJournalAppendIsCutBackAndNotAcknowledged) {
  auto session = openOrFail();
  ASSERT_TRUE(session);
  ASSERT_TRUE(session->apply("add a plant").ok());
  const std::string journal_before = fileText(journal());
  {
    FileSizeLimit full(journal_before.size() + 10);  // not room enough for the line
    generate::JournalEntry entry{2, "add a rug", "0123456789abcdef"};
    EXPECT_FALSE(generate::appendJournal(journal(), entry).ok());
  }
  EXPECT_EQ(fileText(journal()), journal_before) << "half a line was left in the journal";
  ASSERT_TRUE(session->apply("add a rug").ok());
  auto read = generate::readJournal(journal());
  ASSERT_TRUE(read.ok()) << read.error().message;
  EXPECT_EQ(read->entries.size(), 2u);
}

TEST_F(SessionFaults, ASceneWithAnUnknownFieldIsRefusedNamingTheFileAndTheField) {
  // generate edit's policy (docs/scene_format.md): scene files are read Strict, since saving
  // the scene would silently drop what the field said.
  std::string text = fileText(scene_path_);
  const size_t at = text.find("\"category\": ");
  ASSERT_NE(at, std::string::npos);
  text.insert(at, "\"colour\": \"red\", ");
  std::ofstream(scene_path_, std::ios::binary) << text;
  auto session = open();
  ASSERT_FALSE(session.ok());
  EXPECT_NE(session.error().message.find(scene_path_), std::string::npos) << session.error().message;
  EXPECT_NE(session.error().message.find("unknown field 'colour'"), std::string::npos)
      << session.error().message;
  EXPECT_EQ(fileText(scene_path_), text);  // the file is left as it was
}

TEST_F(SessionFaults, AJournalWhoseBaseIsMissingIsRefusedWithWhatToDelete) {
  {
    auto session = openOrFail();
    ASSERT_TRUE(session);
    ASSERT_TRUE(session->apply("add a plant").ok());
  }
  fs::remove(base());
  auto reopened = open();
  ASSERT_FALSE(reopened.ok()) << "a journal without its base was ignored";
  EXPECT_NE(reopened.error().message.find(".base"), std::string::npos) << reopened.error().message;
  EXPECT_NE(reopened.error().message.find("delete " + journal()), std::string::npos)
      << reopened.error().message;
}

TEST_F(SessionFaults, AJournalThatDoesNotBelongToItsBaseIsRefused) {
  {
    auto session = openOrFail();
    ASSERT_TRUE(session);
    ASSERT_TRUE(session->apply("add a plant").ok());
  }
  ASSERT_TRUE(generate::writeSceneFile(generated("There is a bed."), base()).ok());
  auto reopened = open();
  ASSERT_FALSE(reopened.ok());
  EXPECT_NE(reopened.error().message.find("does not belong"), std::string::npos)
      << reopened.error().message;
}

TEST_F(SessionFaults, ASceneChangedOutsideTheSessionIsNeverOverwrittenByTheJournal) {
  {
    auto session = openOrFail();
    ASSERT_TRUE(session);
    ASSERT_TRUE(session->apply("add a plant").ok());
  }
  const Scene regenerated = generated("There is a bed.");
  ASSERT_TRUE(generate::writeSceneFile(regenerated, scene_path_).ok());
  const std::string before = fileText(scene_path_);
  auto reopened = open();
  ASSERT_FALSE(reopened.ok());
  EXPECT_NE(reopened.error().message.find("changed outside"), std::string::npos)
      << reopened.error().message;
  EXPECT_EQ(fileText(scene_path_), before);
}

TEST_F(SessionFaults, AnEmptyJournalNeverRevertsTheScene) {
  std::string edited;
  {
    auto session = openOrFail();
    ASSERT_TRUE(session);
    ASSERT_TRUE(session->apply("add a plant").ok());
    ASSERT_TRUE(session->apply("add a rug").ok());
    edited = generate::sceneToJson(session->editor().scene());
  }
  std::ofstream(journal(), std::ios::trunc).close();
  auto reopened = open();
  ASSERT_TRUE(reopened.ok()) << reopened.error().message;
  EXPECT_EQ(generate::sceneToJson((*reopened)->editor().scene()), edited);
  EXPECT_EQ(fileText(scene_path_), edited) << "the scene file was reverted to the base";
}

TEST_F(SessionFaults, ADuplicatedJournalLineIsRefusedNotReplayed) {
  {
    auto session = openOrFail();
    ASSERT_TRUE(session);
    ASSERT_TRUE(session->apply("add a plant").ok());
    ASSERT_TRUE(session->apply("add a rug").ok());
  }
  std::string text = fileText(journal());
  const size_t last = text.rfind('\n', text.size() - 2);
  text += text.substr(last + 1);  // the last line again
  std::ofstream(journal(), std::ios::trunc | std::ios::binary) << text;
  auto reopened = open();
  ASSERT_FALSE(reopened.ok());
  EXPECT_NE(reopened.error().message.find("duplicated"), std::string::npos)
      << reopened.error().message;
  EXPECT_NE(reopened.error().message.find(":4:"), std::string::npos) << reopened.error().message;
}

TEST_F(SessionFaults, ATornLastLineIsCutOffSoTheNextCommandCanBeReplayed) {
  {
    auto session = openOrFail();
    ASSERT_TRUE(session);
    ASSERT_TRUE(session->apply("add a plant").ok());
  }
  { std::ofstream(journal(), std::ios::app) << "{\"step\":2,\"comm"; }
  {
    auto session = openOrFail();
    ASSERT_TRUE(session);
    ASSERT_TRUE(session->apply("add a rug").ok());
  }
  auto reopened = open();
  ASSERT_TRUE(reopened.ok()) << reopened.error().message;
  EXPECT_EQ((*reopened)->editor().history().size(), 2u);
}

TEST_F(SessionFaults, AModelTheKbLacksIsReportedAndKeptWhenTheSceneIsSaved) {
  auto scene = generate::readSceneFile(scene_path_);
  ASSERT_TRUE(scene.ok());
  ASSERT_FALSE(scene->objects.empty());
  scene->objects.back().model_id = "sh3f:Gone#lamp";
  const std::string changed = scene->objects.back().id;
  ASSERT_TRUE(generate::writeSceneFile(*scene, scene_path_).ok());
  std::vector<std::string> notes;
  auto session = open(&notes);
  ASSERT_TRUE(session.ok()) << session.error().message;
  bool reported = false;
  for (const std::string& n : notes)
    reported = reported || n.find("sh3f:Gone#lamp") != std::string::npos;
  EXPECT_TRUE(reported) << "the missing model was not reported";
  ASSERT_TRUE((*session)->apply("add a plant").ok());
  auto saved = generate::readSceneFile(scene_path_);
  ASSERT_TRUE(saved.ok());
  const generate::SceneObject* object = saved->find(changed);
  ASSERT_NE(object, nullptr);
  EXPECT_EQ(object->model_id, "sh3f:Gone#lamp") << "the model id was dropped on save";
}

TEST_F(SessionFaults, SavingIntoAFolderThatDoesNotExistIsAnErrorAndCreatesNothing) {
  auto session = openOrFail();
  ASSERT_TRUE(session);
  const fs::path missing = dir_.path() / "nonexistent" / "dir";
  auto saved = session->saveAs((missing / "x.json").string());
  ASSERT_FALSE(saved.ok());
  EXPECT_NE(saved.error().message.find("no such folder"), std::string::npos)
      << saved.error().message;
  EXPECT_FALSE(fs::exists(dir_.path() / "nonexistent"));
}

TEST_F(SessionFaults, ACommandThatIsNotUtf8IsRefusedWithItsBytePosition) {
  auto session = openOrFail();
  ASSERT_TRUE(session);
  auto step = session->apply("add a lamp on the desk \xe9");
  ASSERT_FALSE(step.ok());
  EXPECT_NE(step.error().message.find("byte 24 (0xE9)"), std::string::npos) << step.error().message;
  EXPECT_TRUE(session->editor().history().empty());
}

TEST_F(SessionFaults, AddingMoreThanTheCountLimitIsRefusedNamingTheWordsAndTheLimit) {
  auto session = openOrFail();
  ASSERT_TRUE(session);
  for (const char* command :
       {"add 1000000 chairs", "add -3 chairs", "add 0 chairs", "add 101 chairs"}) {
    const auto started = std::chrono::steady_clock::now();
    auto step = session->apply(command);
    ASSERT_FALSE(step.ok()) << command;
    EXPECT_NE(step.error().message.find("chairs"), std::string::npos) << step.error().message;
    EXPECT_NE(step.error().message.find(std::to_string(generate::kMaxObjectsPerCategory)),
              std::string::npos)
        << step.error().message;
    EXPECT_LT(std::chrono::steady_clock::now() - started, std::chrono::seconds(5)) << command;
  }
  EXPECT_TRUE(session->editor().history().empty());
}

// The real tool on a terminal and on a pipe, fed bytes that are not UTF-8.
std::string tool() { return std::string(SCENESEER_BIN_DIR) + "/generate"; }

TEST_F(SessionFaults, EditToolRefusesInvalidBytesFromAPipeWithoutCrashing) {
  const std::string cmd = "printf '\\375\\244\\273\\257\\237\\246\\nshow\\n' | " + tool() +
                          " edit " + scene_path_ + " --kb " + kbtest::realKbPath();
  kbtest::ToolRun r = kbtest::runTool(cmd);
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("not valid UTF-8: byte 1 (0xFD)"), std::string::npos) << r.output;
  // "show" ran after the bad line: the desk, the lamp, the room's door and window.
  const size_t objects = generated("There is a desk with a lamp.").objects.size();
  EXPECT_NE(r.output.find(std::to_string(objects) + " objects; selection"), std::string::npos)
      << "the session went on: " << r.output;
}

TEST_F(SessionFaults, EditToolRefusesInvalidBytesOnATerminalWithoutCrashing) {
  int master = -1;
  const std::string kb_path = kbtest::realKbPath(), generate = tool();
  pid_t pid = forkpty(&master, nullptr, nullptr, nullptr);
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    execl(generate.c_str(), generate.c_str(), "edit", scene_path_.c_str(), "--kb", kb_path.c_str(),
          static_cast<char*>(nullptr));
    _exit(127);
  }
  std::string output;
  auto readFor = [&](std::chrono::milliseconds how_long, const std::string& until) {
    const auto deadline = std::chrono::steady_clock::now() + how_long;
    char buffer[4096];
    fcntl(master, F_SETFL, O_NONBLOCK);
    while (std::chrono::steady_clock::now() < deadline && output.find(until) == std::string::npos) {
      ssize_t n = read(master, buffer, sizeof buffer);
      if (n > 0)
        output.append(buffer, static_cast<size_t>(n));
      else
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  };
  readFor(std::chrono::seconds(60), "edit> ");
  const char bad[] = "\xfd\xa4\xbb\xaf\x9f\xa6\n";
  ASSERT_GT(write(master, bad, sizeof bad - 1), 0);
  readFor(std::chrono::seconds(20), "not done");
  ASSERT_GT(write(master, "quit\n", 5), 0);
  readFor(std::chrono::seconds(5), "\x01");
  int status = 0;
  waitpid(pid, &status, 0);
  close(master);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0)
      << "status " << status << ": " << output;
  EXPECT_NE(output.find("not valid UTF-8: byte 1 (0xFD)"), std::string::npos) << output;
}

}  // namespace
