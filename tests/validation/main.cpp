#include <gtest/gtest.h>

#include "backend.hpp"

int main(int argc, char** argv) {
    ::testing::InitGoogleTest(&argc, argv);
    ::testing::AddGlobalTestEnvironment(new kiesel::testing::BackendEnvironment);
    return RUN_ALL_TESTS();
}
