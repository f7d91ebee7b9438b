# PocketSphinx has no usable imported target (its .pc names a missing include folder).
find_package(PkgConfig REQUIRED)
pkg_check_modules(SPHINX REQUIRED pocketsphinx sphinxbase)
list(FILTER SPHINX_INCLUDE_DIRS EXCLUDE REGEX "^/usr/include/sphinxbase$")
pkg_get_variable(SPHINX_MODELDIR pocketsphinx modeldir)
find_package(Threads REQUIRED)

cogil_module(speech SOURCES jsgf.cpp wav.cpp resample.cpp recognizer.cpp listen.cpp speaker.cpp
                    stream.cpp segmenter.cpp live.cpp speaker_profile.cpp adaptation.cpp mllr.cpp
                    pronunciation.cpp
             DEPS cogil::language)
# Only recognizer.cpp sees the sphinxbase headers (their int64 clashes with OpenCV's).
set_source_files_properties(recognizer.cpp PROPERTIES
  INCLUDE_DIRECTORIES "${SPHINX_INCLUDE_DIRS}"
  COMPILE_DEFINITIONS "COGIL_SPHINX_MODELDIR=\"${SPHINX_MODELDIR}\"")
target_link_libraries(cogil_speech PRIVATE ${SPHINX_LINK_LIBRARIES} Threads::Threads)

# The grammar and the WAV reader (fast); the recogniser, the speaker, live streams and held-out
# voices on synthesized speech (slow).
cogil_test(speech_grammar_wav_test SOURCES test/jsgf_test.cpp test/wav_test.cpp test/test_set.cpp
                                          test/mllr_test.cpp
                                          test/pronunciation_test.cpp
           DEPS cogil::speech Threads::Threads)
cogil_test(speech_test
           SOURCES test/speaker_test.cpp test/listen_test.cpp test/live_test.cpp test/adaptation_test.cpp
                   test/generalize_test.cpp test/test_set.cpp
           DEPS cogil::speech Threads::Threads LABELS slow)
cogil_benchmark(speech_bench SOURCES bench/speech_bench.cpp DEPS cogil::speech)

# Fuzzers' findings in the WAV reader (fast: no recogniser).
cogil_test(wav_regressions_test SOURCES test/wav_regressions_test.cpp DEPS cogil::speech)
