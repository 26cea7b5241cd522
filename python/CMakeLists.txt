# The freecool Python package (pure Python): installed as it is, into
# <prefix>/${FREECOOL_INSTALL_PYTHONDIR}/freecool (Debian's dist-packages layout by default).
install(DIRECTORY freecool DESTINATION ${FREECOOL_INSTALL_PYTHONDIR}
        FILES_MATCHING PATTERN "*.py" PATTERN "__pycache__" EXCLUDE)
