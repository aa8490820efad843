// The studio's HTTP API end to end: `generate serve` on a free port with the default KB, driven
// by cpp-httplib's client (and raw sockets for malformed targets). One server is shared by the
// suite; tests that need their own flags or a restart start their own.
#include <gtest/gtest.h>
#include <httplib.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "kb/kb_fixture.h"
#include "server_process.h"

namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;
using servetest::rawRequest;
using servetest::ServerProcess;

const char* kText = "There is a dining table with a plate.";

/// A page folder with an index, an asset, and a symlink out of it.
struct Folders {
  kbtest::TempDir dir;
  std::string page, scenes;
  Folders() {
    page = (dir.path() / "page").string();
    scenes = (dir.path() / "scenes").string();
    fs::create_directories(dir.path() / "page" / "assets");
    std::ofstream(dir.path() / "page" / "index.html") << "<!doctype html><title>studio</title>";
    std::ofstream(dir.path() / "page" / "assets" / "app.js") << "export {};";
    std::ofstream(dir.path() / "secret.txt") << "secret";
    fs::create_symlink(dir.path() / "secret.txt", dir.path() / "page" / "assets" / "out.txt");
  }
};

class ServeApi : public ::testing::Test {
 public:
  static void SetUpTestSuite() {
    kb_path_ = servetest::realKbPath(&why_not_);
    if (kb_path_.empty()) return;
    folders_ = new Folders;
    server_ = new ServerProcess({"--kb", kb_path_, "--scenes", folders_->scenes, "--page", folders_->page, "--rate",
                                 "0", "--heavy-rate", "0"});
    if (!server_->ok()) why_not_ = "the server did not start: " + server_->log();
  }
  static void TearDownTestSuite() {
    delete server_;
    delete folders_;
    server_ = nullptr;
    folders_ = nullptr;
  }

 protected:
  void SetUp() override {
    if (kb_path_.empty()) GTEST_SKIP() << "SKIPPED: " << why_not_;
    ASSERT_TRUE(server_->ok()) << why_not_;
  }
  static httplib::Client client() {
    httplib::Client c("127.0.0.1", server_->port());
    c.set_read_timeout(120, 0);
    return c;
  }
  static Json post(const std::string& path, const Json& body, int* status = nullptr) {
    auto r = client().Post(path.c_str(), body.dump(), "application/json");
    if (status) *status = r ? r->status : -1;
    return r ? Json::parse(r->body, nullptr, false) : Json();
  }
  static Json get(const std::string& path, int* status = nullptr) {
    auto r = client().Get(path.c_str());
    if (status) *status = r ? r->status : -1;
    return r ? Json::parse(r->body, nullptr, false) : Json();
  }
  /// A new scene of kText (one sample); its id.
  static std::string newScene(long long seed = 1, const std::string& text = kText) {
    int status = 0;
    Json out = post("/api/scenes", {{"text", text}, {"seed", seed}}, &status);
    EXPECT_EQ(status, 201) << out.dump();
    return out.contains("samples") ? out["samples"][0]["id"].get<std::string>() : "";
  }

  static std::string kb_path_, why_not_;
  static Folders* folders_;
  static ServerProcess* server_;
};
std::string ServeApi::kb_path_, ServeApi::why_not_;
Folders* ServeApi::folders_ = nullptr;
ServerProcess* ServeApi::server_ = nullptr;

bool hasObjectOfCategory(const Json& scene, const std::string& category) {
  for (const Json& o : scene["objects"])
    if (o["category"] == category) return true;
  return false;
}

TEST_F(ServeApi, GeneratesSamplesWithTheirParseAndRandomIds) {
  int status = 0;
  Json out = post("/api/scenes", {{"text", kText}, {"seed", 3}, {"samples", 2}, {"condition", "full"}}, &status);
  ASSERT_EQ(status, 201) << out.dump();
  ASSERT_EQ(out["samples"].size(), 2u);
  const std::string a = out["samples"][0]["id"], b = out["samples"][1]["id"];
  EXPECT_NE(a, b);
  for (const std::string& id : {a, b}) {
    EXPECT_EQ(id.size(), 32u);
    EXPECT_EQ(id.find_first_not_of("0123456789abcdef"), std::string::npos) << id;
  }
  EXPECT_EQ(out["samples"][1]["seed"], 4);
  EXPECT_TRUE(out["parse"].contains("template")) << out["parse"].dump();
  EXPECT_FALSE(out["samples"][0]["objects"].empty());
}

TEST_F(ServeApi, ServesTheSceneJsonGlbAndPreview) {
  const std::string id = newScene();
  int status = 0;
  Json scene = get("/api/scenes/" + id, &status);
  ASSERT_EQ(status, 200);
  EXPECT_EQ(scene["format"], "sceneseer-scene");
  EXPECT_TRUE(hasObjectOfCategory(scene, "dining table")) << scene.dump();
  auto glb = client().Get(("/api/scenes/" + id + ".glb").c_str());
  ASSERT_TRUE(glb);
  EXPECT_EQ(glb->status, 200);
  EXPECT_EQ(glb->get_header_value("Content-Type"), "model/gltf-binary");
  EXPECT_EQ(glb->body.substr(0, 4), "glTF");
  auto png = client().Get(("/api/scenes/" + id + "/preview.png?w=160&h=120").c_str());
  ASSERT_TRUE(png);
  EXPECT_EQ(png->status, 200);
  EXPECT_EQ(png->body.substr(1, 3), "PNG");
  Json session = get("/api/scenes/" + id + "/session", &status);
  EXPECT_EQ(status, 200);
  EXPECT_EQ(session["undo_depth"], 0);
  EXPECT_EQ(session["text"], kText);
}

TEST_F(ServeApi, CommandsAnswerWithTheStepAndUndoRedoGoBackAndForth) {
  const std::string id = newScene();
  int status = 0;
  Json step = post("/api/scenes/" + id + "/commands", {{"command", "put a vase on the table"}}, &status);
  ASSERT_EQ(status, 200) << step.dump();
  EXPECT_TRUE(step["ok"].get<bool>());
  ASSERT_EQ(step["added"].size(), 1u) << step.dump();
  const std::string vase = step["added"][0];
  EXPECT_FALSE(step["messages"].empty());
  EXPECT_EQ(step["undo_depth"], 1);
  EXPECT_TRUE(hasObjectOfCategory(get("/api/scenes/" + id), "vase"));

  Json undone = post("/api/scenes/" + id + "/undo", Json::object(), &status);
  ASSERT_EQ(status, 200) << undone.dump();
  EXPECT_EQ(undone["removed"], Json::array({vase}));
  EXPECT_FALSE(hasObjectOfCategory(get("/api/scenes/" + id), "vase"));
  Json redone = post("/api/scenes/" + id + "/redo", Json::object(), &status);
  ASSERT_EQ(status, 200);
  EXPECT_EQ(redone["added"], Json::array({vase}));
  post("/api/scenes/" + id + "/redo", Json::object(), &status);
  EXPECT_EQ(status, 409);  // nothing to redo

  Json refused = post("/api/scenes/" + id + "/commands", {{"command", "remove the unicorn"}}, &status);
  EXPECT_EQ(status, 422);
  EXPECT_FALSE(refused["ok"].get<bool>());
  EXPECT_FALSE(refused["error"].get<std::string>().empty());
}

TEST_F(ServeApi, MovingAnObjectChecksCollisionRoomAndSupport) {
  const std::string id = newScene(1, "There is a dining table with a plate and two chairs.");
  Json scene = get("/api/scenes/" + id);
  const Json* table = nullptr;
  const Json* other = nullptr;
  const Json* child = nullptr;
  for (const Json& o : scene["objects"]) {
    if (o["support"]["parent"] == "floor" && !table) table = &o;
    else if (o["support"]["parent"] == "floor" && !other) other = &o;
    if (o["support"]["parent"] != "floor" && o["support"]["parent"] != "wall" && o["support"]["parent"] != "ceiling")
      child = &o;
  }
  ASSERT_TRUE(table && other) << scene.dump();
  auto put = [&](const std::string& obj, const Json& body, int* status) {
    auto r = client().Put(("/api/scenes/" + id + "/objects/" + obj).c_str(), body.dump(), "application/json");
    *status = r ? r->status : -1;
    return r ? Json::parse(r->body, nullptr, false) : Json();
  };
  int status = 0;
  // Onto another floor object: refused, naming it.
  Json hit = put((*table)["id"], {{"position", {(*other)["position_m"][0], (*other)["position_m"][1]}}}, &status);
  EXPECT_EQ(status, 422) << hit.dump();
  EXPECT_NE(hit["error"].get<std::string>().find("collide"), std::string::npos) << hit.dump();
  // Out of the room: refused.
  Json out = put((*table)["id"], {{"position", {100.0, 100.0}}}, &status);
  EXPECT_EQ(status, 422);
  EXPECT_NE(out["error"].get<std::string>().find("room"), std::string::npos) << out.dump();
  // Turned in place: done, and it says so.
  Json turned = put((*table)["id"], {{"yaw", (*table)["yaw_rad"].get<double>()}}, &status);
  EXPECT_EQ(status, 200) << turned.dump();
  if (child) {
    // A small step on its own support keeps the parent.
    const double x = (*child)["position_m"][0].get<double>() + 0.01, y = (*child)["position_m"][1];
    Json moved = put((*child)["id"], {{"position", {x, y}}}, &status);
    if (status == 200) {
      Json after = get("/api/scenes/" + id);
      for (const Json& o : after["objects"]) {
        if (o["id"] == (*child)["id"]) {
          EXPECT_EQ(o["support"]["parent"], (*child)["support"]["parent"]);
        }
      }
    } else {
      EXPECT_EQ(status, 422) << moved.dump();
    }
  }
  put("no-such-object", {{"yaw", 0}}, &status);
  EXPECT_EQ(status, 404);
  put((*table)["id"], {{"position", "here"}}, &status);
  EXPECT_EQ(status, 400);
}

TEST_F(ServeApi, TheSelectionMakesItMeanTheClickedObject) {
  const std::string id = newScene();
  Json scene = get("/api/scenes/" + id);
  const std::string first = scene["objects"][0]["id"];
  auto r = client().Put(("/api/scenes/" + id + "/selection").c_str(), Json{{"ids", {first}}}.dump(), "application/json");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 200) << r->body;
  Json session = get("/api/scenes/" + id + "/session");
  EXPECT_EQ(session["selection"], Json::array({first}));
  EXPECT_EQ(session["undo_depth"], 0);  // a click is not an undoable step
  auto bad = client().Put(("/api/scenes/" + id + "/selection").c_str(), Json{{"ids", {"nobody-1"}}}.dump(), "application/json");
  ASSERT_TRUE(bad);
  EXPECT_EQ(bad->status, 422);
}

TEST_F(ServeApi, BadJsonUnknownIdsAndOversizeTextGet4xxWithAMessage) {
  auto r = client().Post("/api/scenes", "{\"text\": ", "application/json");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 400);
  EXPECT_NE(Json::parse(r->body)["error"].get<std::string>().find("not JSON"), std::string::npos) << r->body;
  auto huge = client().Post("/api/scenes", "{\"text\": \"a sofa\", \"seed\": 1e400}", "application/json");
  ASSERT_TRUE(huge);
  EXPECT_EQ(huge->status, 400) << huge->body;
  int status = 0;
  Json e = post("/api/scenes", {{"text", std::string(5000, 'a')}}, &status);
  EXPECT_EQ(status, 413);
  EXPECT_NE(e["error"].get<std::string>().find("at most"), std::string::npos);
  e = post("/api/scenes", {{"txt", kText}}, &status);
  EXPECT_EQ(status, 400);
  EXPECT_NE(e["error"].get<std::string>().find("txt"), std::string::npos);
  e = post("/api/scenes", {{"text", kText}, {"samples", 99}}, &status);
  EXPECT_EQ(status, 400);
  e = post("/api/scenes", {{"text", kText}, {"condition", "best"}}, &status);
  EXPECT_EQ(status, 400);
  e = post("/api/scenes", {{"text", "flurble wibble"}}, &status);
  EXPECT_EQ(status, 422) << e.dump();
  EXPECT_FALSE(e["error"].get<std::string>().empty());
  e = post("/api/scenes", Json::array({1, 2}), &status);
  EXPECT_EQ(status, 400);

  e = get("/api/scenes/0123456789abcdef0123456789abcdef", &status);
  EXPECT_EQ(status, 404);
  EXPECT_NE(e["error"].get<std::string>().find("no scene"), std::string::npos);
  get("/api/scenes/..%2f..%2fetc", &status);
  EXPECT_EQ(status, 404);
  post("/api/scenes/0123456789abcdef0123456789abcdef/commands", {{"command", "add a lamp"}}, &status);
  EXPECT_EQ(status, 404);
  const std::string id = newScene();
  e = post("/api/scenes/" + id + "/commands", {{"command", std::string(600, 'x')}}, &status);
  EXPECT_EQ(status, 413);
  e = post("/api/scenes/" + id + "/commands", {{"command", 5}}, &status);
  EXPECT_EQ(status, 400);
  get("/api/nothing-here", &status);
  EXPECT_EQ(status, 404);
}

TEST_F(ServeApi, GarbageOnEveryRouteGets4xxAndTheServerStaysUp) {
  const std::string id = newScene();
  const std::vector<std::string> paths = {"/api/scenes", "/api/scenes/" + id + "/commands",
                                          "/api/scenes/" + id + "/objects/dining-table-1",
                                          "/api/scenes/" + id + "/selection", "/api/scenes/" + id + "/undo"};
  const std::vector<std::string> bodies = {
      "\x01\x02\xff\xfe", "null", "[]", "\"text\"", "{\"text\": 5}", "{\"text\": \"\\ud800\"}",
      "{\"command\": [\"a\"]}", "{\"position\": [1e308, -1e308]}", "{\"position\": [null, 1]}",
      "{\"yaw\": \"north\"}", "{\"ids\": [1, 2]}", "{\"ids\": \"sofa-1\"}", "{\"seed\": 1.5, \"text\": \"a desk\"}",
      "{\"samples\": -1, \"text\": \"a desk\"}", std::string(100000, '[') + std::string(100000, ']'),
      "{\"text\": \"" + std::string(100, '\xc3') + "\"}",
      "{\"command\": \"put a caf\\u00e9 on the t\\u00e4ble \\ud83d\\ude00 \\u00df\\u00df\"}",
      "{\"text\": \"Un caf\\u00e9 \\ud83d\\ude00 with a desk\"}"};
  for (const std::string& path : paths) {
    for (const std::string& body : bodies) {
      auto post = client().Post(path.c_str(), body, "application/json");
      ASSERT_TRUE(post) << path << " " << body.substr(0, 40);
      EXPECT_GE(post->status, 200) << path;
      EXPECT_LT(post->status, 500) << path << " " << body.substr(0, 40) << " -> " << post->body;
      auto put = client().Put(path.c_str(), body, "application/json");
      ASSERT_TRUE(put) << path;
      EXPECT_LT(put->status, 500) << path << " " << body.substr(0, 40) << " -> " << put->body;
    }
  }
  auto health = client().Get("/api/health");
  ASSERT_TRUE(health);
  EXPECT_EQ(health->status, 200);
}

TEST_F(ServeApi, BodiesOverTheLimitGet413BeforeTheyAreRead) {
  auto r = client().Post("/api/scenes", std::string(1024 * 1024, ' '), "application/json");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 413);
  EXPECT_NE(r->body.find("error"), std::string::npos);
}

TEST_F(ServeApi, StaticFilesComeOnlyFromThePageFolder) {
  const int port = server_->port();
  auto status = [&](const std::string& target) {
    return rawRequest(port, "GET " + target + " HTTP/1.1\r\nHost: 127.0.0.1:" + std::to_string(port) +
                                "\r\nConnection: close\r\n\r\n");
  };
  EXPECT_EQ(status("/"), 200);
  EXPECT_EQ(status("/assets/app.js"), 200);
  for (const std::string target :
       {"/../secret.txt", "/assets/../../secret.txt", "/%2e%2e/secret.txt", "/assets/%2E%2E/%2e%2e/secret.txt",
        "/%2e%2e%2fsecret.txt", "//etc/passwd", "/%2fetc%2fpasswd", "/index.html%00.png", "/assets/out.txt",
        "/.%2e/.%2e/etc/passwd", "/assets\\..\\..\\secret.txt"}) {
    const int s = status(target);
    EXPECT_TRUE(s == 400 || s == 404) << target << " answered " << s;
  }
  std::string response;
  rawRequest(port, "GET /%2e%2e/secret.txt HTTP/1.1\r\nHost: 127.0.0.1:" + std::to_string(port) + "\r\n\r\n", &response);
  EXPECT_EQ(response.find("secret\r"), std::string::npos);
  EXPECT_NE(response.find("\"error\""), std::string::npos) << response;
  std::string long_target = "/";
  while (long_target.size() < 6000) long_target += "assets/";
  const int s = status(long_target + "app.js");
  EXPECT_TRUE(s == 400 || s == 414) << s;
}

TEST_F(ServeApi, ModelFilesComeOnlyFromTheModelStore) {
  int status = 0;
  Json found = get("/api/models?q=table&n=3", &status);
  ASSERT_EQ(status, 200) << found.dump();
  ASSERT_FALSE(found["models"].empty());
  const std::string url = found["models"][0]["mesh_url"];
  ASSERT_EQ(url.rfind("/models/", 0), 0u) << url;
  auto glb = client().Get(url.c_str());
  ASSERT_TRUE(glb);
  EXPECT_EQ(glb->status, 200);
  EXPECT_EQ(glb->body.substr(0, 4), "glTF");
  const int port = server_->port();
  for (const std::string target : {"/models/../default.kb", "/models/%2e%2e/default.kb", "/models//etc/passwd"}) {
    const int s = rawRequest(port, "GET " + target + " HTTP/1.1\r\nHost: 127.0.0.1:" + std::to_string(port) +
                                       "\r\nConnection: close\r\n\r\n");
    EXPECT_TRUE(s == 400 || s == 404) << target << " answered " << s;
  }
}

TEST_F(ServeApi, RefusesCorsPreflightForeignOriginsAndNonJsonBodies) {
  const int port = server_->port();
  const std::string host = "Host: 127.0.0.1:" + std::to_string(port) + "\r\n";
  std::string response;
  EXPECT_EQ(rawRequest(port, "OPTIONS /api/scenes HTTP/1.1\r\n" + host +
                                 "Origin: http://evil.example\r\nAccess-Control-Request-Method: POST\r\n"
                                 "Connection: close\r\n\r\n",
                       &response),
            405);
  EXPECT_EQ(response.find("Access-Control-Allow"), std::string::npos) << response;
  const std::string body = Json{{"text", kText}}.dump();
  EXPECT_EQ(rawRequest(port, "POST /api/scenes HTTP/1.1\r\n" + host +
                                 "Origin: http://evil.example\r\nContent-Type: application/json\r\nContent-Length: " +
                                 std::to_string(body.size()) + "\r\nConnection: close\r\n\r\n" + body),
            403);
  EXPECT_EQ(rawRequest(port, "POST /api/scenes HTTP/1.1\r\n" + host + "Content-Type: text/plain\r\nContent-Length: " +
                                 std::to_string(body.size()) + "\r\nConnection: close\r\n\r\n" + body),
            415);
  auto r = client().Get("/api/health");
  ASSERT_TRUE(r);
  EXPECT_FALSE(r->has_header("Access-Control-Allow-Origin"));
  EXPECT_EQ(r->get_header_value("X-Content-Type-Options"), "nosniff");
}

TEST_F(ServeApi, AnswersOnlyToItsOwnHostName) {
  const int port = server_->port();
  std::string response;
  EXPECT_EQ(rawRequest(port, "GET /api/health HTTP/1.1\r\nHost: rebind.example:" + std::to_string(port) +
                                 "\r\nConnection: close\r\n\r\n",
                       &response),
            403);
  EXPECT_EQ(rawRequest(port, "GET /api/health HTTP/1.1\r\nHost: localhost:" + std::to_string(port) +
                                 "\r\nConnection: close\r\n\r\n"),
            200);
}

TEST_F(ServeApi, SessionsAreIsolated) {
  const std::string a = newScene(), b = newScene();
  ASSERT_NE(a, b);
  const Json before = get("/api/scenes/" + b);
  int status = 0;
  post("/api/scenes/" + a + "/commands", {{"command", "put a vase on the table"}}, &status);
  ASSERT_EQ(status, 200);
  EXPECT_EQ(get("/api/scenes/" + b)["objects"], before["objects"]);
  EXPECT_EQ(get("/api/scenes/" + b + "/session")["undo_depth"], 0);
  post("/api/scenes/" + b + "/undo", Json::object(), &status);
  EXPECT_EQ(status, 409);  // b has nothing to undo; a's step is not b's
  EXPECT_TRUE(hasObjectOfCategory(get("/api/scenes/" + a), "vase"));
}

TEST_F(ServeApi, AnswersModelSearchAndCategoryPriors) {
  int status = 0;
  Json models = get("/api/models?q=red+lamp&n=5", &status);
  ASSERT_EQ(status, 200);
  EXPECT_LE(models["models"].size(), 5u);
  get("/api/models", &status);
  EXPECT_EQ(status, 400);
  Json stats = get("/api/stats/plate", &status);
  ASSERT_EQ(status, 200) << stats.dump();
  EXPECT_EQ(stats["category"], "plate");
  EXPECT_TRUE(stats.contains("support_parents"));
  EXPECT_TRUE(stats.contains("positions"));
  get("/api/stats/flurbleflarp", &status);
  EXPECT_EQ(status, 404);
  Json categories = get("/api/categories", &status);
  EXPECT_EQ(status, 200);
  EXPECT_FALSE(categories["categories"].empty());
}

TEST_F(ServeApi, ScenesSurviveARestartOfTheServer) {
  Folders folders;
  std::string id, vase;
  {
    ServerProcess first({"--kb", kb_path_, "--scenes", folders.scenes, "--page", folders.page});
    ASSERT_TRUE(first.ok()) << first.log();
    httplib::Client c("127.0.0.1", first.port());
    c.set_read_timeout(120, 0);
    auto made = c.Post("/api/scenes", Json{{"text", kText}}.dump(), "application/json");
    ASSERT_TRUE(made && made->status == 201) << (made ? made->body : "no answer");
    id = Json::parse(made->body)["samples"][0]["id"];
    auto step = c.Post(("/api/scenes/" + id + "/commands").c_str(), Json{{"command", "put a vase on the table"}}.dump(),
                       "application/json");
    ASSERT_TRUE(step && step->status == 200) << (step ? step->body : "no answer");
    vase = Json::parse(step->body)["added"][0];
    EXPECT_EQ(first.stop(), 0);
  }
  EXPECT_TRUE(fs::exists(fs::path(folders.scenes) / id / "scene.json.journal"));
  ServerProcess second({"--kb", kb_path_, "--scenes", folders.scenes, "--page", folders.page});
  ASSERT_TRUE(second.ok()) << second.log();
  httplib::Client c("127.0.0.1", second.port());
  c.set_read_timeout(120, 0);
  auto scene = c.Get(("/api/scenes/" + id).c_str());
  ASSERT_TRUE(scene && scene->status == 200);
  EXPECT_TRUE(hasObjectOfCategory(Json::parse(scene->body), "vase"));
  auto session = c.Get(("/api/scenes/" + id + "/session").c_str());
  ASSERT_TRUE(session);
  EXPECT_EQ(Json::parse(session->body)["undo_depth"], 1);
  auto undone = c.Post(("/api/scenes/" + id + "/undo").c_str(), "", "application/json");
  ASSERT_TRUE(undone);
  EXPECT_EQ(undone->status, 200);
  EXPECT_EQ(Json::parse(undone->body)["removed"], Json::array({vase}));
}

TEST_F(ServeApi, ScenesSurviveAKilledServer) {
  // SIGKILL: nothing is flushed; the journal alone brings the command back.
  Folders folders;
  std::string id, vase;
  {
    ServerProcess first({"--kb", kb_path_, "--scenes", folders.scenes, "--page", folders.page});
    ASSERT_TRUE(first.ok()) << first.log();
    httplib::Client c("127.0.0.1", first.port());
    c.set_read_timeout(120, 0);
    auto made = c.Post("/api/scenes", Json{{"text", kText}}.dump(), "application/json");
    ASSERT_TRUE(made && made->status == 201) << (made ? made->body : "no answer");
    id = Json::parse(made->body)["samples"][0]["id"];
    auto step = c.Post(("/api/scenes/" + id + "/commands").c_str(), Json{{"command", "put a vase on the table"}}.dump(),
                       "application/json");
    ASSERT_TRUE(step && step->status == 200) << (step ? step->body : "no answer");
    vase = Json::parse(step->body)["added"][0];
    first.kill9();
  }
  EXPECT_TRUE(fs::exists(fs::path(folders.scenes) / id / "scene.json.journal"));
  ServerProcess second({"--kb", kb_path_, "--scenes", folders.scenes, "--page", folders.page});
  ASSERT_TRUE(second.ok()) << second.log();
  httplib::Client c("127.0.0.1", second.port());
  c.set_read_timeout(120, 0);
  auto scene = c.Get(("/api/scenes/" + id).c_str());
  ASSERT_TRUE(scene && scene->status == 200);
  EXPECT_TRUE(hasObjectOfCategory(Json::parse(scene->body), "vase"));
  auto session = c.Get(("/api/scenes/" + id + "/session").c_str());
  ASSERT_TRUE(session);
  EXPECT_EQ(Json::parse(session->body)["undo_depth"], 1);
  auto undone = c.Post(("/api/scenes/" + id + "/undo").c_str(), "", "application/json");
  ASSERT_TRUE(undone);
  EXPECT_EQ(undone->status, 200);
  EXPECT_EQ(Json::parse(undone->body)["removed"], Json::array({vase}));
}

TEST_F(ServeApi, LimitsRequestsPerClient) {
  Folders folders;
  ServerProcess limited({"--kb", kb_path_, "--scenes", folders.scenes, "--page", folders.page, "--rate", "2"});
  ASSERT_TRUE(limited.ok()) << limited.log();
  httplib::Client c("127.0.0.1", limited.port());
  int refused = 0;
  std::string retry_after;
  for (int i = 0; i < 600 && refused == 0; ++i) {
    auto r = c.Get("/api/health");
    ASSERT_TRUE(r);
    if (r->status == 429) {
      ++refused;
      retry_after = r->get_header_value("Retry-After");
      EXPECT_NE(r->body.find("too many"), std::string::npos);
    }
  }
  EXPECT_EQ(refused, 1);
  EXPECT_FALSE(retry_after.empty());
}

TEST_F(ServeApi, WarnsWhenListeningBeyondLoopback) {
  Folders folders;
  ServerProcess open({"--kb", kb_path_, "--scenes", folders.scenes, "--page", folders.page, "--host", "0.0.0.0"});
  ASSERT_TRUE(open.ok()) << open.log();
  EXPECT_NE(open.log().find("warning"), std::string::npos) << open.log();
}

TEST_F(ServeApi, BindsToLoopbackByDefault) {
  // The address line of the shared server names 127.0.0.1.
  EXPECT_NE(server_->log().find("http://127.0.0.1:"), std::string::npos) << server_->log();
}

}  // namespace
