// The observation model interface lives in grl/observation_models/observation_model.h; this header
// is kept so that both include paths name the same class.
#pragma once

#include "grl/observation_models/observation_model.h"
