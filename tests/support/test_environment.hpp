// Sets up a test process the same way whether CTest or a person starts it.
#pragma once

namespace facet::test {

// Takes `--facet-backend NAME` (into $FACET_TEST_BACKEND) and `--facet-sync-validation` (into
// $FACET_VK_SYNC_VALIDATION) out of argv, and gives the shader cache, Mesa's
// runtime folder and the image output folder defaults inside the build tree when they are unset.
void prepareEnvironment(int& argc, char** argv);
// True when Catch is only asked to list tests, which needs no device.
bool listingOnly(int argc, char** argv);

} // namespace facet::test
