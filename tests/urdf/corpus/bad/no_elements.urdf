<!-- expect: 0: no <robot> element -->

