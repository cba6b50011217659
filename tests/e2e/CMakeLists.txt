# end-to-end tests: the programs' command line, and an outside project built against the
# installed package.
find_program(BASH bash REQUIRED)
if(PLAYFUL_BUILD_SIMULATIONS)
  add_test(NAME e2e.command_line
           COMMAND ${BASH} ${CMAKE_CURRENT_SOURCE_DIR}/command_line.sh ${PROJECT_BINARY_DIR}/bin
                   ${CMAKE_CURRENT_BINARY_DIR}/command_line)
  set_tests_properties(e2e.command_line PROPERTIES TIMEOUT 600)
  add_test(NAME e2e.frames
           COMMAND ${BASH} ${CMAKE_CURRENT_SOURCE_DIR}/frames.sh ${PROJECT_BINARY_DIR}/bin ${CMAKE_CURRENT_BINARY_DIR}/frames)
  set_tests_properties(e2e.frames PROPERTIES TIMEOUT 300)
  add_test(NAME e2e.checkpoint
           COMMAND ${BASH} ${CMAKE_CURRENT_SOURCE_DIR}/checkpoint.sh ${PROJECT_BINARY_DIR}/bin
                   ${CMAKE_CURRENT_BINARY_DIR}/checkpoint)
  set_tests_properties(e2e.checkpoint PROPERTIES TIMEOUT 600)
  # faults made on purpose: full disk, size limit, two runs, re-runs, gnuplot (reliability.md)
  add_test(NAME e2e.faults
           COMMAND ${BASH} ${CMAKE_CURRENT_SOURCE_DIR}/faults.sh ${PROJECT_BINARY_DIR}/bin
                   ${CMAKE_CURRENT_BINARY_DIR}/faults)
  set_tests_properties(e2e.faults PROPERTIES TIMEOUT 300)
  add_test(NAME e2e.programs
           COMMAND ${BASH} ${CMAKE_CURRENT_SOURCE_DIR}/programs.sh ${PROJECT_BINARY_DIR}/bin
                   ${CMAKE_CURRENT_BINARY_DIR}/programs)
  set_tests_properties(e2e.programs PROPERTIES TIMEOUT 300)
  # every program's series and metrics, hashed, against tests/e2e/golden.sha256
  add_test(NAME e2e.golden
           COMMAND ${BASH} ${CMAKE_CURRENT_SOURCE_DIR}/golden.sh ${PROJECT_BINARY_DIR}/bin
                   ${CMAKE_CURRENT_BINARY_DIR}/golden)
  set_tests_properties(e2e.golden PROPERTIES TIMEOUT 600)
  # the replay viewer in chromium (docs/viewer.md); its npm packages from scripts/install-web.sh,
  # in this build folder's web/ when installed there, else in the source tree's build/web
  set(web_modules "${PROJECT_BINARY_DIR}/web/node_modules")
  if(NOT EXISTS "${web_modules}/playwright-core/package.json")
    set(web_modules "${PROJECT_SOURCE_DIR}/build/web/node_modules")
  endif()
  set(PLAYFUL_WEB_MODULES "${web_modules}"
      CACHE PATH "three and playwright-core for the replay viewer's browser test")
  add_test(NAME e2e.replay_browser
           COMMAND ${BASH} ${CMAKE_CURRENT_SOURCE_DIR}/replay_browser.sh ${PROJECT_BINARY_DIR}/bin
                   ${PLAYFUL_WEB_MODULES} ${CMAKE_CURRENT_BINARY_DIR}/replay_browser)
  set_tests_properties(e2e.replay_browser PROPERTIES TIMEOUT 300)
  # the docs' parameter tables are the programs' --params (scripts/param-tables.py)
  find_program(PYTHON3_TABLES python3)
  if(PYTHON3_TABLES)
    file(GLOB PLAYFUL_DOCS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/docs/*.md)
    add_test(NAME e2e.param_tables
             COMMAND ${PYTHON3_TABLES} ${PROJECT_SOURCE_DIR}/scripts/param-tables.py
                     ${PROJECT_BINARY_DIR}/bin --check ${PLAYFUL_DOCS})
  endif()
  # playful-sweep (docs/sweeps.md): plan, bad specs, the lock, exec and collect without a
  # scheduler; a sweep with GNU parallel; a sweep on a local Slurm cluster the test starts
  find_program(PYTHON3 python3)
  if(PYTHON3)
    add_test(NAME e2e.sweep_units
             COMMAND ${PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/sweep_units.py ${PROJECT_BINARY_DIR}/bin
                     ${CMAKE_CURRENT_BINARY_DIR}/sweep_units)
  else()
    add_test(NAME e2e.sweep_units COMMAND ${BASH} -c "echo 'SKIP: python3 not found'; exit 77")
  endif()
  add_test(NAME e2e.sweep_parallel
           COMMAND ${BASH} ${CMAKE_CURRENT_SOURCE_DIR}/sweep_parallel.sh ${PROJECT_BINARY_DIR}/bin
                   ${CMAKE_CURRENT_BINARY_DIR}/sweep_parallel)
  add_test(NAME e2e.sweep_slurm
           COMMAND ${BASH} ${CMAKE_CURRENT_SOURCE_DIR}/sweep_slurm.sh ${PROJECT_BINARY_DIR}/bin
                   ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/sweep_slurm)
  set_tests_properties(e2e.sweep_units e2e.sweep_parallel e2e.sweep_slurm
                       PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77)
  set_tests_properties(e2e.sweep_slurm PROPERTIES RUN_SERIAL TRUE)
endif()
# the layers as built: includes only downward, no ODE in control or render, no GL in physics, no
# dynamic_cast in the library (docs/architecture.md)
find_program(PYTHON3_LAYERS python3)
if(PYTHON3_LAYERS)
  add_test(NAME e2e.layers COMMAND ${PYTHON3_LAYERS} ${CMAKE_CURRENT_SOURCE_DIR}/layers.py ${PROJECT_SOURCE_DIR})
else()
  add_test(NAME e2e.layers COMMAND ${BASH} -c "echo 'SKIP: python3 not found'; exit 77")
  set_tests_properties(e2e.layers PROPERTIES SKIP_RETURN_CODE 77)
endif()
add_test(NAME e2e.install
         COMMAND ${BASH} ${CMAKE_CURRENT_SOURCE_DIR}/install.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/install)
set_tests_properties(e2e.install PROPERTIES TIMEOUT 900 RUN_SERIAL TRUE)
# the tutorial's programs (docs/writing-a-simulation.md), built against the installed package
add_test(NAME e2e.docs_samples
         COMMAND ${BASH} ${CMAKE_CURRENT_SOURCE_DIR}/docs_samples.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/docs_samples)
set_tests_properties(e2e.docs_samples PROPERTIES TIMEOUT 900 RUN_SERIAL TRUE)
