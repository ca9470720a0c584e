# Offline tools. They may use Qt Gui (image writing) and meshoptimizer; the core stays Qt-free.
add_subdirectory(character_generator)
