add_module(capture
  SOURCES
    src/csv.cpp
  PUBLIC
    Threads::Threads)
