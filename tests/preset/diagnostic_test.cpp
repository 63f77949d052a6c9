// Diagnostics (preset/diagnostic.cpp): one line for a user, naming the file, the field and the
// problem.
#include <gtest/gtest.h>

#include "preset/diagnostic.h"

using namespace motionlab;

TEST(PresetParse, DiagnosticToStringNamesFileFieldAndMessage) {
    EXPECT_EQ((PresetDiagnostic{"a.json", "motion.closed", "expected a boolean"}).toString(),
              "a.json: motion.closed: expected a boolean");
    EXPECT_EQ((PresetDiagnostic{"a.json", "", "file not found"}).toString(),
              "a.json: file not found");
}
