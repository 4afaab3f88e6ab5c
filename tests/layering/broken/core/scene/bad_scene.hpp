// Fixture of the Layering.RejectsForbiddenIncludes test (tests/layering/expect_rejected.cmake):
// never compiled. Lines 5 and 6 break the layering; line 4 does not.
#pragma once
#include "core/types.hpp"
#include "oracle/oracle.hpp"
  #  include <app/run_job.hpp>
