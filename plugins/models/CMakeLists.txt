# One line per plugin folder.
