// The control channel's message parser: every malformed or unexpected message is rejected with
// the field named, and a valid one yields exactly its fields.
#include "app/net/control_protocol.hpp"

#include <gtest/gtest.h>

namespace ptnav::app::net {
namespace {

TEST(ControlProtocol, ParsesAnAdd) {
  const ParseResult r = parse_edit_message(
      R"({"v": 1, "req": 7, "op": "add", "kind": "box", "value": {"center": [1, 2, 0.5], "size": [1, 1, 1]}})");
  ASSERT_EQ(r.status, ParseStatus::kOk) << r.error;
  EXPECT_EQ(r.message.op, Op::kAdd);
  EXPECT_EQ(*r.message.kind, ItemKind::kBox);
  EXPECT_EQ(*r.message.req, 7);
  EXPECT_EQ(r.message.value["center"][1], 2);
}

TEST(ControlProtocol, ParsesMoveRotateStartReorder) {
  auto ok = [](const char* text) {
    const ParseResult r = parse_edit_message(text);
    EXPECT_EQ(r.status, ParseStatus::kOk) << text << ": " << r.error;
    return r.message;
  };
  const EditMessage move = ok(R"({"v":1,"op":"move","id":"box-1","position":[3.5,-2]})");
  EXPECT_EQ(move.id, "box-1");
  EXPECT_DOUBLE_EQ(*move.x, 3.5);
  EXPECT_DOUBLE_EQ(*move.y, -2.0);
  EXPECT_DOUBLE_EQ(*ok(R"({"v":1,"op":"rotate","id":"box-1","yaw":0.5})").yaw, 0.5);
  const EditMessage start = ok(R"({"v":1,"op":"set_start","pose":[1,2,3]})");
  EXPECT_DOUBLE_EQ(*start.yaw, 3.0);
  EXPECT_EQ(*ok(R"({"v":1,"op":"reorder_goal","id":"goal-2","index":0})").index, 0);
  EXPECT_EQ(ok(R"({"v":1,"op":"save"})").path, "");
  EXPECT_EQ(ok(R"({"v":1,"op":"save","path":"a.yaml"})").path, "a.yaml");
  for (const char* op : {"undo", "redo", "new", "get", "run", "stop", "reset", "select"}) {
    EXPECT_EQ(parse_edit_message(std::string(R"({"v":1,"op":")") + op + "\"}").status, ParseStatus::kOk) << op;
  }
}

struct Bad {
  const char* text;
  ParseStatus status;
  const char* field;  // the error starts with it
};

class ControlProtocolBad : public ::testing::TestWithParam<Bad> {};

TEST_P(ControlProtocolBad, IsRejectedNamingTheField) {
  const ParseResult r = parse_edit_message(GetParam().text);
  EXPECT_EQ(r.status, GetParam().status) << GetParam().text;
  EXPECT_EQ(r.error.rfind(GetParam().field, 0), 0u) << "error: " << r.error;
}

INSTANTIATE_TEST_SUITE_P(
    Messages, ControlProtocolBad,
    ::testing::Values(Bad{"", ParseStatus::kMalformed, "message"}, Bad{"{", ParseStatus::kMalformed, "message"},
                      Bad{"[1, 2]", ParseStatus::kMalformed, "message"},
                      Bad{R"({"v":1,"op":"add","kind":"box","value":{"size":[NaN,1,1]}})", ParseStatus::kMalformed, "message"},
                      Bad{R"({"op":"undo"})", ParseStatus::kBadField, "v"},
                      Bad{R"({"v":2,"op":"undo"})", ParseStatus::kBadField, "v"},
                      Bad{R"({"v":"1","op":"undo"})", ParseStatus::kBadField, "v"},
                      Bad{R"({"v":1})", ParseStatus::kBadField, "op"},
                      Bad{R"({"v":1,"op":"explode"})", ParseStatus::kBadField, "op"},
                      Bad{R"({"v":1,"op":"undo","id":"x"})", ParseStatus::kBadField, "id"},
                      Bad{R"({"v":1,"op":"add","kind":"box","value":{},"colour":1})", ParseStatus::kBadField, "colour"},
                      Bad{R"({"v":1,"op":"add","value":{}})", ParseStatus::kBadField, "kind"},
                      Bad{R"({"v":1,"op":"add","kind":"tree","value":{}})", ParseStatus::kBadField, "kind"},
                      Bad{R"({"v":1,"op":"add","kind":"box"})", ParseStatus::kBadField, "value"},
                      Bad{R"({"v":1,"op":"add","kind":"box","value":{"size":[1e999,1,1]}})", ParseStatus::kMalformed, "message"},
                      Bad{R"({"v":1,"op":"move","id":"a","position":[1]})", ParseStatus::kBadField, "position"},
                      Bad{R"({"v":1,"op":"move","id":"a","position":[1,"2"]})", ParseStatus::kBadField, "position[1]"},
                      Bad{R"({"v":1,"op":"move","position":[1,2]})", ParseStatus::kBadField, "id"},
                      Bad{R"({"v":1,"op":"rotate","id":"a","yaw":-1e400})", ParseStatus::kMalformed, "message"},
                      Bad{R"({"v":1,"op":"set_start","pose":[1,2]})", ParseStatus::kBadField, "pose"},
                      Bad{R"({"v":1,"op":"reorder_goal","id":"g","index":1.5})", ParseStatus::kBadField, "index"},
                      Bad{R"({"v":1,"op":"load"})", ParseStatus::kBadField, "path"},
                      Bad{R"({"v":1,"op":"save","path":3})", ParseStatus::kBadField, "path"},
                      Bad{R"({"v":1,"req":"x","op":"undo"})", ParseStatus::kBadField, "req"},
                      // found by edit_message_fuzz: an empty key gave ": unknown field ..."
                      Bad{R"({"v":1,"op":"undo","":1})", ParseStatus::kBadField, "\"\": unknown field"}));

// Found while writing edit_message_fuzz: 400 000 nested arrays (800 kB, under the size limit)
// overflowed the stack (the JSON library copies values recursively) and killed the server.
TEST(ControlProtocol, RefusesDeepNestingWithoutOverflowingTheStack) {
  const std::size_t n = 400000;
  const std::string deep = R"({"v":1,"op":"add","kind":"box","value":)" + std::string(n, '[') + std::string(n, ']') + "}";
  const ParseResult r = parse_edit_message(deep);
  EXPECT_EQ(r.status, ParseStatus::kMalformed);
  EXPECT_EQ(r.error.rfind("message: nested", 0), 0u) << r.error;
  // brackets inside strings do not count; 32 levels are fine
  const std::string ok = R"({"v":1,"op":"select","id":"[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[["})";
  EXPECT_EQ(parse_edit_message(ok).status, ParseStatus::kOk);
  const std::string d32 = R"({"v":1,"op":"add","kind":"box","value":)" + std::string(31, '[') + std::string(31, ']') + "}";
  EXPECT_EQ(parse_edit_message(d32).status, ParseStatus::kOk);
}

TEST(ControlProtocol, EchoesTheRequestNumberEvenOnErrors) {
  const ParseResult r = parse_edit_message(R"({"v":1,"req":42,"op":"explode"})");
  EXPECT_EQ(r.status, ParseStatus::kBadField);
  ASSERT_TRUE(r.req);
  EXPECT_EQ(*r.req, 42);
}

TEST(ControlProtocol, RejectsMoreThanOneMebibyte) {
  std::string big = R"({"v":1,"op":"new","pad":")" + std::string(kMaxMessageBytes, 'x') + "\"}";
  EXPECT_EQ(parse_edit_message(big).status, ParseStatus::kTooLarge);
}

TEST(ControlProtocol, NeverThrowsOnSeededRandomBytes) {
  std::uint64_t s = 12345;
  const std::string seed = R"({"v":1,"op":"add","kind":"box","value":{"center":[1,2,0.5],"size":[1,1,1]}})";
  for (int i = 0; i < 2000; ++i) {
    std::string t = seed;
    for (int k = 0; k < 3; ++k) {
      s = s * 6364136223846793005ull + 1442695040888963407ull;
      t[(s >> 33) % t.size()] = static_cast<char>((s >> 17) & 0xff);
    }
    EXPECT_NO_THROW((void)parse_edit_message(t));
  }
}

}  // namespace
}  // namespace ptnav::app::net
