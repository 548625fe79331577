#include <gtest/gtest.h>
TEST(Foreign, Placeholder) {}
