add_module(capture
  SOURCES
    src/csv.cpp
    src/frame.cpp
    src/sentence_script.cpp
  PUBLIC
    Threads::Threads)
