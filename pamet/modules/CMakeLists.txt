# pamet's actor modules: thin wrappers of the pure models (see kinds.hpp).
cog_library(cog_pamet_modules SOURCES registry.cpp kinds.cpp kinds_movers.cpp kinds_controllers.cpp
  kinds_actions.cpp kinds_triggers.cpp kinds_bodies.cpp kinds_transforms.cpp transform_params.cpp finger_body.cpp DEPS cog_pamet cog_actors)
cog_test(pamet_modules_test SOURCES modules_test.cpp registry_test.cpp DEPS cog_pamet_modules)
cog_test(pamet_position_parameter_test SOURCES position_parameter_test.cpp DEPS cog_pamet_modules)
cog_test(pamet_finger_modules_test SOURCES finger_test.cpp DEPS cog_pamet_modules)
cog_test(pamet_transform_modules_test SOURCES transform_modules_test.cpp DEPS cog_pamet_modules)
