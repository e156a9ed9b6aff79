# The rosdep keys package.xml may use beyond the ROS packages that rospkg finds on this
# machine, checked by hand against rosdistro's rosdep/base.yaml and rosdep/python.yaml
# (catkin_lint cannot load a rosdep database here: test/unit/test_package_xml.py checks
# package.xml against this list instead). Each key with what it installs on Debian.
ros:
  # ROS packages that Debian ships as Python modules without a package.xml
  - diagnostic_updater
  - dynamic_reconfigure
  - actionlib
system:
  python3-yaml: python3-yaml
  python3-numpy: python3-numpy
  python3-opencv: python3-opencv
  python3-scipy: python3-scipy
  python3-matplotlib: python3-matplotlib
  python3-rospkg: python3-rospkg
  python3-pybullet-pip: pip pybullet
  python3-dask: python3-dask
  python3-distributed: python3-distributed
  python3-pytest: python3-pytest
  python3-xlib: python3-xlib
  python3-catkin-lint: catkin-lint
  python3-psutil: python3-psutil
# Python modules imported under another name than their rosdep key
modules:
  yaml: python3-yaml
  numpy: python3-numpy
  cv2: python3-opencv
  scipy: python3-scipy
  matplotlib: python3-matplotlib
  rospkg: python3-rospkg
  pybullet: python3-pybullet-pip
  dask: python3-dask
  distributed: python3-distributed
  pytest: python3-pytest
  Xlib: python3-xlib
  psutil: python3-psutil
