#include <gtest/gtest.h>
TEST(Tbp, Placeholder) {}
