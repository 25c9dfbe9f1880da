# Behaviour tests (rostest): wheelchair_rostest(<feature> [ARGS name:=value ...]).
