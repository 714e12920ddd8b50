# The pg/config.h
# with its built-in default; `sar` reads this file unless --config names another. Every key is
# os"), everits, angles as noted.
,
boot:                        # TurtleBot 0 / ake one scan
 .h
# with its built-in default; `s,ar`  range_r