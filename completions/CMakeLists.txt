# Bash completion of strainwatch, installed where bash-completion loads it on demand
# (Debian: /usr/share/bash-completion/completions/strainwatch).
include(GNUInstallDirs)
install(FILES ${CMAKE_CURRENT_SOURCE_DIR}/strainwatch.bash
        DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions
        RENAME strainwatch)
