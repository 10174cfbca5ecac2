"""Reading tables and writing outputs: whole files or none."""
