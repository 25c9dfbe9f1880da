"""wheelchair_nav's Python library: what the scripts (scripts/) and the Python tests (test/) share.

The generated message, service and dynamic_reconfigure modules (wheelchair_nav.msg, .srv, .cfg)
live in this package too: catkin joins them in the devel space and installs them together.
"""
