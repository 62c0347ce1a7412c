add_module(capture
  SOURCES
    src/csv.cpp
    src/sentence_script.cpp
  PUBLIC
    Threads::Threads)
