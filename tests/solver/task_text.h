// tests/solver/task_text.h — what the task-file tests share.
//
// Owns the helpers of the tests that edit a task file's text and read it
// back: one replacement in the text, the check that a bad file is one line
// naming the file, the line and the field, and the toy biped loaded with
// its kinematics computed.
#pragma once

#include <gtest/gtest.h>

#include <string>

#include "offboard/solver/mujoco_support.h"
#include "offboard/task/task_spec.h"
#include "test_models.h"

namespace hrp2::task::testing {

// s with its first `from` replaced by `to` (a test failure when s has none).
inline std::string replaced(std::string s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) s.replace(at, from.size(), to);
  return s;
}

// The message for a bad file read as `source`: one line, the file, the
// line (any when empty), and `what`.
inline void expectError(const std::string& yaml, const std::string& source, const std::string& line,
                        const std::string& what) {
  auto t = parseTaskText(yaml, source);
  ASSERT_FALSE(t) << "accepted: " << what;
  const std::string& msg = t.error().message;
  EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
  EXPECT_NE(msg.find(line.empty() ? source + ":" : source + ":" + line + ":"), std::string::npos) << msg;
  EXPECT_NE(msg.find(what), std::string::npos) << msg;
}

struct Toy {
  mj::ModelPtr model;
  mj::DataPtr data;
};

// The toy biped (test_models.h) at its model's start, stages computed.
inline Toy loadToy() {
  Toy t;
  auto m = mj::loadModelFromString(solver::testing::kToyBipedXml);
  EXPECT_TRUE(m);
  t.model = std::move(m.value());
  auto d = mj::makeData(t.model.get());
  EXPECT_TRUE(d);
  t.data = std::move(d.value());
  mj_forward(t.model.get(), t.data.get());
  return t;
}

}  // namespace hrp2::task::testing
