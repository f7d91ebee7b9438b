#include <gtest/gtest.h>
#include "executive/executive.h"
TEST(Executive, Placeholder) {}
