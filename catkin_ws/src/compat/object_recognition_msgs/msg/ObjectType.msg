# Identifies an object in an object database (compat copy of the ROS Noetic definition;
# field names and types must stay exactly as upstream so the md5sum matches).

# Unique key of the object in the database named by `db`.
string key

# Database parameters as a JSON or YAML string.
string db
