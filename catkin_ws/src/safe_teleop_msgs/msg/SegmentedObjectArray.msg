# All objects grounded for one ObstacleCommand.
Header header
SegmentedObject[] objects

# Phrases that were asked for but not found in the image.
string[] not_found
