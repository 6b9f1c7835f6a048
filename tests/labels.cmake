# Labels of the tests, read by CTest after the tests GoogleTest discovered (so they can be
# named here): `ctest -L slow` runs the tests of five seconds or more on 2 cores,
# `ctest -LE slow` the quick rest (about 90 s). Measured from CTest's own cost data,
# December 2026; a test that grows past five seconds belongs here.
set(broach_slow_gtests
    HemisphereRadiation.WithTheLidHeaveAndSurgeMatchHulme1982Within2Percent
    RunCli.ForcesAddNamedColumnsToTheCsvAndTheStoreAndChangeNothingElse
    RetardationHemisphere.HeaveKernelReproducesBemThroughOgilvieWithin2Percent
    WaveDriftConsistency.TimeDomainMeanForceAgainstFarFieldAtZeroSpeed
    SweepCli.SigkillAtRandomMomentsThenResumeEndsAsAnUninterruptedSweep
    SurfThresholdCli.CaseModeAndBadOptions
    FixedCylinderDrift.FarFieldMatchesHavelock1940
    CalmCli.StabilityGivesTheCriterionAndASpiralThatAgree)
if(BROACH_CHECK_TEST_NAMES)
  # At configure time (tests/CMakeLists.txt): every name must be a TEST of the sources, so a
  # renamed test cannot lose its label unnoticed.
  file(GLOB_RECURSE sources ${CMAKE_CURRENT_LIST_DIR}/*_test.cpp)
  set(all "")
  foreach(f IN LISTS sources)
    file(READ ${f} text)
    string(APPEND all "${text}")
  endforeach()
  foreach(t IN LISTS broach_slow_gtests)
    string(REPLACE "." ", " declared "${t}")
    string(FIND "${all}" "(${declared})" at)
    if(at EQUAL -1)
      message(FATAL_ERROR "tests/labels.cmake names ${t}, which no *_test.cpp declares")
    endif()
  endforeach()
else()
  foreach(t IN LISTS broach_slow_gtests)
    set_tests_properties(${t} PROPERTIES LABELS slow)
  endforeach()
endif()
