# A camera level whose rate table does not exist (tests/CMakeLists.txt).
kinect:
  rgb:
    level: medium
detection:
  rate_table: /nonexistent/nosuch.csv
