// Shared by the conformance shaders.
#pragma once
const float kTestPi = 3.14159265358979;
