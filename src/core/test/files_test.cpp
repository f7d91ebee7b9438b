#include <gtest/gtest.h>
#include "core/files.h"
#include "core/error.h"
TEST(Scene, Placeholder) { EXPECT_TRUE(true); }
