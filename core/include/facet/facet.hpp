// The whole public API of Facet's RHI.
#pragma once

#include "facet/backend.hpp"
#include "facet/capabilities.hpp"
#include "facet/command_list.hpp"
#include "facet/descriptions.hpp"
#include "facet/device.hpp"
#include "facet/error.hpp"
#include "facet/format.hpp"
#include "facet/frames_in_flight.hpp"
#include "facet/image.hpp"
#include "facet/log.hpp"
#include "facet/program_paths.hpp"
#include "facet/resources.hpp"
#include "facet/shader_compiler.hpp"
