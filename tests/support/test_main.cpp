// GoogleTest entry point. With FIXDEC_TRAP_FPE=1 (the debug preset's test run sets it) invalid
// operations, division by zero and overflow raise SIGFPE instead of silently making NaN/Inf.
#include <gtest/gtest.h>

#include <cfenv>
#include <cstdlib>
#include <cstring>

int main(int argc, char** argv)
{
    ::testing::InitGoogleTest(&argc, argv);
    if (const char* trap = std::getenv("FIXDEC_TRAP_FPE"); trap && std::strcmp(trap, "1") == 0)
        feenableexcept(FE_INVALID | FE_DIVBYZERO | FE_OVERFLOW);
    return RUN_ALL_TESTS();
}
