# A link added in another directory, after the guard was declared.
target_link_libraries(config PUBLIC replay)
