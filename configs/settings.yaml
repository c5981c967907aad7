# Setting groups and selection maps per relay, written by `ied settings derive`
# from the grid model; the sGroup values stand in the SCD as well.
relays:
  R1011:
    relay: R1011
    width_a: 90.0
    groups:
    - sGroup: 1
      lower_a: 816.2
      upper_a: 906.2
      StrVal: 487.75
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 2
      lower_a: 546.2
      upper_a: 636.2
      StrVal: 273.1
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 3
      lower_a: 456.2
      upper_a: 546.2
      StrVal: 278.39
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 4
      lower_a: 366.2
      upper_a: 456.2
      StrVal: 271.49
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 5
      lower_a: 276.2
      upper_a: 366.2
      StrVal: 138.1
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 6
      lower_a: 50.0
      upper_a: 140.0
      StrVal: 50.0
      TmMult: 0.025
      curve: standard inverse/IEC
    selection:
    - lines_out:
      - L611
      sources_out:
      - S1
      min_fault_a: 906.2
      floor_a: 289.65
      blind: false
      sGroup: 1
    - lines_out:
      - L611
      sources_out: []
      min_fault_a: 899.91
      floor_a: 428.0
      blind: false
      sGroup: 1
    - lines_out:
      - L611
      sources_out:
      - S2
      min_fault_a: 885.17
      floor_a: 429.46
      blind: false
      sGroup: 1
    - lines_out:
      - L611
      sources_out:
      - S3
      min_fault_a: 872.51
      floor_a: 477.42
      blind: false
      sGroup: 1
    - lines_out:
      - L611
      sources_out:
      - S8
      min_fault_a: 856.62
      floor_a: 436.63
      blind: false
      sGroup: 1
    - lines_out:
      - L611
      sources_out:
      - S6
      min_fault_a: 845.15
      floor_a: 487.75
      blind: false
      sGroup: 1
    - lines_out:
      - L914
      sources_out:
      - S6
      min_fault_a: 570.73
      floor_a: 188.62
      blind: false
      sGroup: 2
    - lines_out:
      - L1314
      sources_out:
      - S6
      min_fault_a: 558.86
      floor_a: 102.08
      blind: false
      sGroup: 2
    - lines_out:
      - L56
      sources_out:
      - S6
      min_fault_a: 547.57
      floor_a: 219.62
      blind: false
      sGroup: 2
    - lines_out:
      - L78
      sources_out:
      - S6
      min_fault_a: 518.54
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out:
      - L914
      sources_out:
      - S8
      min_fault_a: 505.37
      floor_a: 106.98
      blind: false
      sGroup: 3
    - lines_out:
      - L1314
      sources_out:
      - S8
      min_fault_a: 497.54
      floor_a: 116.37
      blind: false
      sGroup: 3
    - lines_out:
      - L613
      sources_out:
      - S6
      min_fault_a: 491.54
      floor_a: 247.21
      blind: false
      sGroup: 3
    - lines_out:
      - L56
      sources_out:
      - S8
      min_fault_a: 490.44
      floor_a: 206.4
      blind: false
      sGroup: 3
    - lines_out:
      - L25
      sources_out:
      - S6
      min_fault_a: 489.32
      floor_a: 78.04
      blind: false
      sGroup: 3
    - lines_out:
      - L914
      sources_out:
      - S1
      min_fault_a: 485.99
      floor_a: 100.14
      blind: false
      sGroup: 3
    - lines_out:
      - L914
      sources_out: []
      min_fault_a: 484.58
      floor_a: 101.28
      blind: false
      sGroup: 3
    - lines_out:
      - L1213
      sources_out:
      - S6
      min_fault_a: 481.78
      floor_a: 198.42
      blind: false
      sGroup: 3
    - lines_out:
      - L612
      sources_out:
      - S6
      min_fault_a: 481.05
      floor_a: 273.54
      blind: false
      sGroup: 3
    - lines_out:
      - L23
      sources_out:
      - S6
      min_fault_a: 478.87
      floor_a: 63.57
      blind: false
      sGroup: 3
    - lines_out:
      - L1314
      sources_out: []
      min_fault_a: 477.83
      floor_a: 109.64
      blind: false
      sGroup: 3
    - lines_out:
      - L47
      sources_out:
      - S6
      min_fault_a: 477.31
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out: []
      sources_out:
      - S6
      min_fault_a: 476.02
      floor_a: 278.39
      blind: false
      sGroup: 3
    - lines_out:
      - L1314
      sources_out:
      - S1
      min_fault_a: 474.42
      floor_a: 123.12
      blind: false
      sGroup: 3
    - lines_out:
      - L79
      sources_out:
      - S6
      min_fault_a: 470.43
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out:
      - L45
      sources_out:
      - S6
      min_fault_a: 462.82
      floor_a: 53.91
      blind: false
      sGroup: 3
    - lines_out:
      - L56
      sources_out:
      - S1
      min_fault_a: 452.93
      floor_a: 146.53
      blind: false
      sGroup: 4
    - lines_out:
      - L914
      sources_out:
      - S2
      min_fault_a: 450.46
      floor_a: 114.19
      blind: false
      sGroup: 4
    - lines_out:
      - L56
      sources_out: []
      min_fault_a: 447.41
      floor_a: 213.05
      blind: false
      sGroup: 4
    - lines_out:
      - L12
      sources_out:
      - S6
      min_fault_a: 445.86
      floor_a: 51.42
      blind: false
      sGroup: 4
    - lines_out:
      - L613
      sources_out:
      - S8
      min_fault_a: 444.26
      floor_a: 224.45
      blind: false
      sGroup: 4
    - lines_out:
      - L15
      sources_out:
      - S6
      min_fault_a: 444.16
      floor_a: 83.31
      blind: false
      sGroup: 4
    - lines_out:
      - L1314
      sources_out:
      - S2
      min_fault_a: 444.11
      floor_a: 118.16
      blind: false
      sGroup: 4
    - lines_out:
      - L613
      sources_out:
      - S1
      min_fault_a: 442.34
      floor_a: 162.26
      blind: false
      sGroup: 4
    - lines_out:
      - L25
      sources_out:
      - S8
      min_fault_a: 440.85
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L45
      sources_out:
      - S1
      min_fault_a: 439.19
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L613
      sources_out: []
      min_fault_a: 436.27
      floor_a: 220.37
      blind: false
      sGroup: 4
    - lines_out:
      - L47
      sources_out: []
      min_fault_a: 435.58
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L25
      sources_out:
      - S1
      min_fault_a: 433.89
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L1213
      sources_out:
      - S1
      min_fault_a: 433.83
      floor_a: 146.29
      blind: false
      sGroup: 4
    - lines_out:
      - L23
      sources_out:
      - S1
      min_fault_a: 433.43
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L1213
      sources_out:
      - S8
      min_fault_a: 432.68
      floor_a: 178.0
      blind: false
      sGroup: 4
    - lines_out:
      - L45
      sources_out: []
      min_fault_a: 432.25
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L914
      sources_out:
      - S3
      min_fault_a: 432.18
      floor_a: 101.8
      blind: false
      sGroup: 4
    - lines_out:
      - L12
      sources_out:
      - S1
      min_fault_a: 431.82
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L15
      sources_out:
      - S1
      min_fault_a: 431.82
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L24
      sources_out:
      - S6
      min_fault_a: 430.86
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out: []
      sources_out:
      - S1
      min_fault_a: 430.78
      floor_a: 219.23
      blind: false
      sGroup: 4
    - lines_out:
      - L612
      sources_out:
      - S8
      min_fault_a: 430.14
      floor_a: 245.87
      blind: false
      sGroup: 4
    - lines_out:
      - L612
      sources_out:
      - S1
      min_fault_a: 430.04
      floor_a: 181.7
      blind: false
      sGroup: 4
    - lines_out:
      - L34
      sources_out:
      - S6
      min_fault_a: 429.45
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L12
      sources_out: []
      min_fault_a: 429.38
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L56
      sources_out:
      - S2
      min_fault_a: 429.22
      floor_a: 206.65
      blind: false
      sGroup: 4
    - lines_out:
      - L23
      sources_out: []
      min_fault_a: 428.67
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L25
      sources_out: []
      min_fault_a: 427.95
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L1213
      sources_out: []
      min_fault_a: 427.34
      floor_a: 175.32
      blind: false
      sGroup: 4
    - lines_out:
      - L23
      sources_out:
      - S8
      min_fault_a: 426.79
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L78
      sources_out: []
      min_fault_a: 426.13
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L78
      sources_out:
      - S8
      min_fault_a: 426.13
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out: []
      sources_out:
      - S8
      min_fault_a: 426.13
      floor_a: 244.17
      blind: false
      sGroup: 4
    - lines_out:
      - L47
      sources_out:
      - S1
      min_fault_a: 425.71
      floor_a: 80.38
      blind: false
      sGroup: 4
    - lines_out:
      - L1314
      sources_out:
      - S3
      min_fault_a: 425.63
      floor_a: 123.08
      blind: false
      sGroup: 4
    - lines_out: []
      sources_out: []
      min_fault_a: 424.35
      floor_a: 240.75
      blind: false
      sGroup: 4
    - lines_out:
      - L612
      sources_out: []
      min_fault_a: 422.74
      floor_a: 241.53
      blind: false
      sGroup: 4
    - lines_out:
      - L47
      sources_out:
      - S2
      min_fault_a: 419.82
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L613
      sources_out:
      - S2
      min_fault_a: 418.68
      floor_a: 219.27
      blind: false
      sGroup: 4
    - lines_out:
      - L15
      sources_out: []
      min_fault_a: 417.75
      floor_a: 79.31
      blind: false
      sGroup: 4
    - lines_out:
      - L49
      sources_out:
      - S6
      min_fault_a: 417.74
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L56
      sources_out:
      - S3
      min_fault_a: 414.51
      floor_a: 215.96
      blind: false
      sGroup: 4
    - lines_out:
      - L45
      sources_out:
      - S8
      min_fault_a: 413.13
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L24
      sources_out:
      - S1
      min_fault_a: 413.07
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L23
      sources_out:
      - S2
      min_fault_a: 412.66
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L45
      sources_out:
      - S2
      min_fault_a: 412.19
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L1213
      sources_out:
      - S2
      min_fault_a: 410.6
      floor_a: 174.69
      blind: false
      sGroup: 4
    - lines_out:
      - L25
      sources_out:
      - S2
      min_fault_a: 409.55
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out: []
      sources_out:
      - S2
      min_fault_a: 408.01
      floor_a: 239.79
      blind: false
      sGroup: 4
    - lines_out:
      - L612
      sources_out:
      - S2
      min_fault_a: 406.78
      floor_a: 242.17
      blind: false
      sGroup: 4
    - lines_out:
      - L34
      sources_out:
      - S1
      min_fault_a: 406.36
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L24
      sources_out: []
      min_fault_a: 405.42
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L613
      sources_out:
      - S3
      min_fault_a: 405.38
      floor_a: 248.68
      blind: false
      sGroup: 4
    - lines_out:
      - L12
      sources_out:
      - S8
      min_fault_a: 405.12
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L47
      sources_out:
      - S3
      min_fault_a: 404.84
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L78
      sources_out:
      - S2
      min_fault_a: 401.57
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L15
      sources_out:
      - S2
      min_fault_a: 400.79
      floor_a: 67.29
      blind: false
      sGroup: 4
    - lines_out:
      - L34
      sources_out: []
      min_fault_a: 399.53
      floor_a: 59.97
      blind: false
      sGroup: 4
    - lines_out:
      - L1213
      sources_out:
      - S3
      min_fault_a: 398.64
      floor_a: 197.25
      blind: false
      sGroup: 4
    - lines_out:
      - L24
      sources_out:
      - S2
      min_fault_a: 397.48
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L12
      sources_out:
      - S2
      min_fault_a: 396.66
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out: []
      sources_out:
      - S3
      min_fault_a: 396.48
      floor_a: 267.79
      blind: false
      sGroup: 4
    - lines_out:
      - L25
      sources_out:
      - S3
      min_fault_a: 395.42
      floor_a: 51.76
      blind: false
      sGroup: 4
    - lines_out:
      - L612
      sources_out:
      - S3
      min_fault_a: 394.83
      floor_a: 271.49
      blind: false
      sGroup: 4
    - lines_out:
      - L79
      sources_out: []
      min_fault_a: 394.38
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L45
      sources_out:
      - S3
      min_fault_a: 390.86
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L15
      sources_out:
      - S3
      min_fault_a: 389.52
      floor_a: 52.67
      blind: false
      sGroup: 4
    - lines_out:
      - L47
      sources_out:
      - S8
      min_fault_a: 389.04
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L49
      sources_out:
      - S1
      min_fault_a: 387.41
      floor_a: 81.72
      blind: false
      sGroup: 4
    - lines_out:
      - L23
      sources_out:
      - S3
      min_fault_a: 386.74
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L15
      sources_out:
      - S8
      min_fault_a: 386.69
      floor_a: 54.1
      blind: false
      sGroup: 4
    - lines_out:
      - L34
      sources_out:
      - S3
      min_fault_a: 385.86
      floor_a: 68.11
      blind: false
      sGroup: 4
    - lines_out:
      - L34
      sources_out:
      - S2
      min_fault_a: 385.24
      floor_a: 61.95
      blind: false
      sGroup: 4
    - lines_out:
      - L12
      sources_out:
      - S3
      min_fault_a: 384.05
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L79
      sources_out:
      - S2
      min_fault_a: 380.59
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L49
      sources_out: []
      min_fault_a: 379.57
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L24
      sources_out:
      - S8
      min_fault_a: 377.18
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L24
      sources_out:
      - S3
      min_fault_a: 375.37
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L49
      sources_out:
      - S8
      min_fault_a: 372.98
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L34
      sources_out:
      - S8
      min_fault_a: 369.97
      floor_a: 56.66
      blind: false
      sGroup: 4
    - lines_out:
      - L79
      sources_out:
      - S1
      min_fault_a: 369.84
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L49
      sources_out:
      - S2
      min_fault_a: 367.04
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L79
      sources_out:
      - S8
      min_fault_a: 365.76
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L79
      sources_out:
      - S3
      min_fault_a: 361.67
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L78
      sources_out:
      - S3
      min_fault_a: 361.35
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L78
      sources_out:
      - S1
      min_fault_a: 359.98
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L49
      sources_out:
      - S3
      min_fault_a: 357.59
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L910
      sources_out:
      - S1
      min_fault_a: 78.68
      floor_a: 50.0
      blind: true
      sGroup: 6
    - lines_out:
      - L910
      sources_out: []
      min_fault_a: 77.01
      floor_a: 50.0
      blind: true
      sGroup: 6
    - lines_out:
      - L910
      sources_out:
      - S2
      min_fault_a: 76.34
      floor_a: 50.0
      blind: true
      sGroup: 6
    - lines_out:
      - L910
      sources_out:
      - S8
      min_fault_a: 76.32
      floor_a: 50.0
      blind: true
      sGroup: 6
    - lines_out:
      - L910
      sources_out:
      - S3
      min_fault_a: 75.91
      floor_a: 50.0
      blind: true
      sGroup: 6
    - lines_out:
      - L910
      sources_out:
      - S6
      min_fault_a: 73.61
      floor_a: 50.0
      blind: true
      sGroup: 6
  R109:
    relay: R109
    width_a: 40.0
    groups:
    - sGroup: 1
      lower_a: 398.67
      upper_a: 438.67
      StrVal: 199.34
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 2
      lower_a: 358.67
      upper_a: 398.67
      StrVal: 179.34
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 3
      lower_a: 318.67
      upper_a: 358.67
      StrVal: 159.34
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 4
      lower_a: 278.67
      upper_a: 318.67
      StrVal: 218.33
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 5
      lower_a: 238.67
      upper_a: 278.67
      StrVal: 217.94
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 6
      lower_a: 198.67
      upper_a: 238.67
      StrVal: 179.83
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 7
      lower_a: 158.67
      upper_a: 198.67
      StrVal: 79.34
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 8
      lower_a: 78.67
      upper_a: 118.67
      StrVal: 50.17
      TmMult: 0.025
      curve: standard inverse/IEC
    selection:
    - lines_out:
      - L1314
      sources_out:
      - S8
      min_fault_a: 438.67
      floor_a: 50.0
      blind: false
      sGroup: 1
    - lines_out:
      - L1314
      sources_out:
      - S3
      min_fault_a: 432.39
      floor_a: 50.0
      blind: false
      sGroup: 1
    - lines_out:
      - L1314
      sources_out:
      - S1
      min_fault_a: 423.96
      floor_a: 50.0
      blind: false
      sGroup: 1
    - lines_out:
      - L1314
      sources_out:
      - S2
      min_fault_a: 419.4
      floor_a: 50.0
      blind: false
      sGroup: 1
    - lines_out:
      - L1314
      sources_out: []
      min_fault_a: 419.04
      floor_a: 50.0
      blind: false
      sGroup: 1
    - lines_out:
      - L914
      sources_out:
      - S8
      min_fault_a: 410.04
      floor_a: 117.16
      blind: false
      sGroup: 1
    - lines_out:
      - L914
      sources_out:
      - S3
      min_fault_a: 403.19
      floor_a: 127.59
      blind: false
      sGroup: 1
    - lines_out:
      - L914
      sources_out:
      - S1
      min_fault_a: 393.94
      floor_a: 126.25
      blind: false
      sGroup: 2
    - lines_out:
      - L914
      sources_out: []
      min_fault_a: 390.3
      floor_a: 117.41
      blind: false
      sGroup: 2
    - lines_out:
      - L914
      sources_out:
      - S2
      min_fault_a: 389.99
      floor_a: 112.42
      blind: false
      sGroup: 2
    - lines_out:
      - L613
      sources_out:
      - S8
      min_fault_a: 350.56
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out:
      - L613
      sources_out:
      - S3
      min_fault_a: 347.99
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out:
      - L613
      sources_out:
      - S1
      min_fault_a: 344.27
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out:
      - L613
      sources_out:
      - S2
      min_fault_a: 339.81
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out:
      - L613
      sources_out: []
      min_fault_a: 337.15
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out:
      - L612
      sources_out:
      - S8
      min_fault_a: 320.63
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out:
      - L612
      sources_out:
      - S3
      min_fault_a: 318.27
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L612
      sources_out:
      - S1
      min_fault_a: 313.98
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L79
      sources_out:
      - S1
      min_fault_a: 311.44
      floor_a: 186.99
      blind: false
      sGroup: 4
    - lines_out:
      - L612
      sources_out:
      - S2
      min_fault_a: 310.96
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L79
      sources_out:
      - S3
      min_fault_a: 310.48
      floor_a: 207.53
      blind: false
      sGroup: 4
    - lines_out:
      - L49
      sources_out:
      - S8
      min_fault_a: 309.2
      floor_a: 158.55
      blind: false
      sGroup: 4
    - lines_out:
      - L79
      sources_out:
      - S8
      min_fault_a: 308.98
      floor_a: 200.95
      blind: false
      sGroup: 4
    - lines_out:
      - L78
      sources_out:
      - S3
      min_fault_a: 308.66
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L612
      sources_out: []
      min_fault_a: 308.59
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L47
      sources_out:
      - S8
      min_fault_a: 308.32
      floor_a: 163.07
      blind: false
      sGroup: 4
    - lines_out:
      - L45
      sources_out:
      - S3
      min_fault_a: 308.06
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L1213
      sources_out:
      - S8
      min_fault_a: 306.77
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L45
      sources_out:
      - S8
      min_fault_a: 306.57
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L34
      sources_out:
      - S8
      min_fault_a: 305.91
      floor_a: 63.0
      blind: false
      sGroup: 4
    - lines_out:
      - L79
      sources_out: []
      min_fault_a: 305.58
      floor_a: 190.36
      blind: false
      sGroup: 4
    - lines_out:
      - L24
      sources_out:
      - S8
      min_fault_a: 305.37
      floor_a: 88.8
      blind: false
      sGroup: 4
    - lines_out:
      - L79
      sources_out:
      - S2
      min_fault_a: 305.07
      floor_a: 196.4
      blind: false
      sGroup: 4
    - lines_out:
      - L1213
      sources_out:
      - S3
      min_fault_a: 304.45
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L49
      sources_out:
      - S3
      min_fault_a: 303.82
      floor_a: 170.93
      blind: false
      sGroup: 4
    - lines_out:
      - L24
      sources_out:
      - S3
      min_fault_a: 302.29
      floor_a: 85.55
      blind: false
      sGroup: 4
    - lines_out:
      - L49
      sources_out:
      - S1
      min_fault_a: 302.19
      floor_a: 176.79
      blind: false
      sGroup: 4
    - lines_out:
      - L1213
      sources_out:
      - S1
      min_fault_a: 301.57
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L78
      sources_out:
      - S2
      min_fault_a: 301.54
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L23
      sources_out:
      - S3
      min_fault_a: 301.53
      floor_a: 67.18
      blind: false
      sGroup: 4
    - lines_out:
      - L34
      sources_out:
      - S1
      min_fault_a: 299.8
      floor_a: 124.27
      blind: false
      sGroup: 4
    - lines_out:
      - L12
      sources_out:
      - S3
      min_fault_a: 299.47
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L12
      sources_out:
      - S8
      min_fault_a: 299.11
      floor_a: 60.6
      blind: false
      sGroup: 4
    - lines_out:
      - L78
      sources_out: []
      min_fault_a: 299.01
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L78
      sources_out:
      - S8
      min_fault_a: 299.01
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out: []
      sources_out:
      - S8
      min_fault_a: 299.01
      floor_a: 216.95
      blind: false
      sGroup: 4
    - lines_out:
      - L24
      sources_out:
      - S1
      min_fault_a: 298.76
      floor_a: 105.47
      blind: false
      sGroup: 4
    - lines_out:
      - L49
      sources_out:
      - S2
      min_fault_a: 298.15
      floor_a: 151.65
      blind: false
      sGroup: 4
    - lines_out:
      - L45
      sources_out:
      - S1
      min_fault_a: 297.53
      floor_a: 72.77
      blind: false
      sGroup: 4
    - lines_out:
      - L1213
      sources_out:
      - S2
      min_fault_a: 297.12
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L56
      sources_out:
      - S1
      min_fault_a: 296.82
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L23
      sources_out:
      - S8
      min_fault_a: 296.8
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out: []
      sources_out:
      - S3
      min_fault_a: 296.79
      floor_a: 218.33
      blind: false
      sGroup: 4
    - lines_out:
      - L1213
      sources_out: []
      min_fault_a: 296.45
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L49
      sources_out: []
      min_fault_a: 296.31
      floor_a: 154.96
      blind: false
      sGroup: 4
    - lines_out:
      - L34
      sources_out:
      - S3
      min_fault_a: 295.83
      floor_a: 82.65
      blind: false
      sGroup: 4
    - lines_out:
      - L45
      sources_out:
      - S2
      min_fault_a: 295.07
      floor_a: 56.75
      blind: false
      sGroup: 4
    - lines_out:
      - L34
      sources_out:
      - S2
      min_fault_a: 294.96
      floor_a: 74.25
      blind: false
      sGroup: 4
    - lines_out:
      - L56
      sources_out: []
      min_fault_a: 294.53
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L56
      sources_out:
      - S2
      min_fault_a: 294.35
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out: []
      sources_out:
      - S1
      min_fault_a: 294.3
      floor_a: 208.3
      blind: false
      sGroup: 4
    - lines_out:
      - L56
      sources_out:
      - S8
      min_fault_a: 294.27
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L56
      sources_out:
      - S3
      min_fault_a: 294.17
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L47
      sources_out:
      - S1
      min_fault_a: 294.13
      floor_a: 169.93
      blind: false
      sGroup: 4
    - lines_out:
      - L25
      sources_out:
      - S3
      min_fault_a: 293.72
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L34
      sources_out: []
      min_fault_a: 293.17
      floor_a: 71.09
      blind: false
      sGroup: 4
    - lines_out:
      - L47
      sources_out:
      - S3
      min_fault_a: 293.15
      floor_a: 165.61
      blind: false
      sGroup: 4
    - lines_out:
      - L25
      sources_out:
      - S8
      min_fault_a: 292.94
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L15
      sources_out:
      - S8
      min_fault_a: 292.85
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L12
      sources_out:
      - S1
      min_fault_a: 292.17
      floor_a: 64.34
      blind: false
      sGroup: 4
    - lines_out:
      - L15
      sources_out:
      - S1
      min_fault_a: 292.16
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L12
      sources_out:
      - S2
      min_fault_a: 291.79
      floor_a: 92.37
      blind: false
      sGroup: 4
    - lines_out:
      - L24
      sources_out:
      - S2
      min_fault_a: 291.62
      floor_a: 100.34
      blind: false
      sGroup: 4
    - lines_out:
      - L23
      sources_out:
      - S1
      min_fault_a: 290.99
      floor_a: 95.63
      blind: false
      sGroup: 4
    - lines_out:
      - L24
      sources_out: []
      min_fault_a: 290.97
      floor_a: 94.68
      blind: false
      sGroup: 4
    - lines_out: []
      sources_out:
      - S2
      min_fault_a: 289.84
      floor_a: 207.52
      blind: false
      sGroup: 4
    - lines_out:
      - L45
      sources_out: []
      min_fault_a: 289.44
      floor_a: 69.94
      blind: false
      sGroup: 4
    - lines_out: []
      sources_out: []
      min_fault_a: 289.32
      floor_a: 205.83
      blind: false
      sGroup: 4
    - lines_out:
      - L25
      sources_out:
      - S1
      min_fault_a: 288.43
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L47
      sources_out: []
      min_fault_a: 288.42
      floor_a: 155.1
      blind: false
      sGroup: 4
    - lines_out:
      - L25
      sources_out:
      - S2
      min_fault_a: 288.38
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L12
      sources_out: []
      min_fault_a: 287.83
      floor_a: 85.71
      blind: false
      sGroup: 4
    - lines_out:
      - L47
      sources_out:
      - S2
      min_fault_a: 287.77
      floor_a: 159.37
      blind: false
      sGroup: 4
    - lines_out:
      - L78
      sources_out:
      - S1
      min_fault_a: 287.43
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L23
      sources_out: []
      min_fault_a: 286.26
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L15
      sources_out:
      - S3
      min_fault_a: 286.24
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L15
      sources_out: []
      min_fault_a: 286.1
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L23
      sources_out:
      - S2
      min_fault_a: 285.98
      floor_a: 52.9
      blind: false
      sGroup: 4
    - lines_out:
      - L15
      sources_out:
      - S2
      min_fault_a: 282.32
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L25
      sources_out: []
      min_fault_a: 281.62
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L1314
      sources_out:
      - S6
      min_fault_a: 280.71
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L914
      sources_out:
      - S6
      min_fault_a: 269.63
      floor_a: 130.75
      blind: false
      sGroup: 5
    - lines_out:
      - L79
      sources_out:
      - S6
      min_fault_a: 251.0
      floor_a: 217.94
      blind: false
      sGroup: 5
    - lines_out:
      - L47
      sources_out:
      - S6
      min_fault_a: 224.67
      floor_a: 167.27
      blind: false
      sGroup: 6
    - lines_out:
      - L49
      sources_out:
      - S6
      min_fault_a: 209.56
      floor_a: 179.83
      blind: false
      sGroup: 6
    - lines_out:
      - L613
      sources_out:
      - S6
      min_fault_a: 205.75
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L45
      sources_out:
      - S6
      min_fault_a: 203.9
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L34
      sources_out:
      - S6
      min_fault_a: 203.54
      floor_a: 78.68
      blind: false
      sGroup: 6
    - lines_out:
      - L24
      sources_out:
      - S6
      min_fault_a: 200.31
      floor_a: 85.83
      blind: false
      sGroup: 6
    - lines_out:
      - L78
      sources_out:
      - S6
      min_fault_a: 188.91
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L612
      sources_out:
      - S6
      min_fault_a: 187.88
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L1213
      sources_out:
      - S6
      min_fault_a: 185.23
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out: []
      sources_out:
      - S6
      min_fault_a: 177.6
      floor_a: 167.08
      blind: true
      sGroup: 2
    - lines_out:
      - L23
      sources_out:
      - S6
      min_fault_a: 175.11
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L25
      sources_out:
      - S6
      min_fault_a: 174.93
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L12
      sources_out:
      - S6
      min_fault_a: 174.71
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L15
      sources_out:
      - S6
      min_fault_a: 117.66
      floor_a: 50.0
      blind: false
      sGroup: 8
    - lines_out:
      - L1011
      sources_out:
      - S1
      min_fault_a: 78.87
      floor_a: 50.17
      blind: false
      sGroup: 8
    - lines_out:
      - L1011
      sources_out: []
      min_fault_a: 77.23
      floor_a: 50.0
      blind: true
      sGroup: 8
    - lines_out:
      - L1011
      sources_out:
      - S2
      min_fault_a: 76.45
      floor_a: 50.0
      blind: true
      sGroup: 8
    - lines_out:
      - L1011
      sources_out:
      - S8
      min_fault_a: 76.26
      floor_a: 50.0
      blind: true
      sGroup: 8
    - lines_out:
      - L1011
      sources_out:
      - S3
      min_fault_a: 75.86
      floor_a: 50.0
      blind: true
      sGroup: 8
    - lines_out:
      - L1011
      sources_out:
      - S6
      min_fault_a: 75.01
      floor_a: 50.0
      blind: true
      sGroup: 8
    - lines_out:
      - L611
      sources_out:
      - S1
      min_fault_a: 51.18
      floor_a: 50.0
      blind: true
      sGroup: 8
    - lines_out:
      - L611
      sources_out: []
      min_fault_a: 50.07
      floor_a: 50.0
      blind: true
      sGroup: 8
    - lines_out:
      - L611
      sources_out:
      - S2
      min_fault_a: 49.56
      floor_a: 50.0
      blind: true
      sGroup: 8
    - lines_out:
      - L611
      sources_out:
      - S8
      min_fault_a: 49.44
      floor_a: 50.0
      blind: true
      sGroup: 8
    - lines_out:
      - L611
      sources_out:
      - S3
      min_fault_a: 49.18
      floor_a: 50.0
      blind: true
      sGroup: 8
    - lines_out:
      - L611
      sources_out:
      - S6
      min_fault_a: 48.63
      floor_a: 50.0
      blind: true
      sGroup: 8
    - lines_out:
      - L56
      sources_out:
      - S6
      min_fault_a: 33.66
      floor_a: 50.0
      blind: true
      sGroup: 8
  R1110:
    relay: R1110
    width_a: 75.0
    groups:
    - sGroup: 1
      lower_a: 685.39
      upper_a: 760.39
      StrVal: 429.44
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 2
      lower_a: 535.39
      upper_a: 610.39
      StrVal: 427.0
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 3
      lower_a: 460.39
      upper_a: 535.39
      StrVal: 237.27
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 4
      lower_a: 385.39
      upper_a: 460.39
      StrVal: 256.17
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 5
      lower_a: 310.39
      upper_a: 385.39
      StrVal: 155.2
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 6
      lower_a: 235.39
      upper_a: 310.39
      StrVal: 117.7
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 7
      lower_a: 85.39
      upper_a: 160.39
      StrVal: 50.0
      TmMult: 0.025
      curve: standard inverse/IEC
    selection:
    - lines_out:
      - L910
      sources_out:
      - S6
      min_fault_a: 760.39
      floor_a: 429.44
      blind: false
      sGroup: 1
    - lines_out:
      - L910
      sources_out: []
      min_fault_a: 597.04
      floor_a: 385.02
      blind: false
      sGroup: 2
    - lines_out:
      - L910
      sources_out:
      - S1
      min_fault_a: 588.36
      floor_a: 297.33
      blind: false
      sGroup: 2
    - lines_out:
      - L910
      sources_out:
      - S2
      min_fault_a: 583.9
      floor_a: 396.73
      blind: false
      sGroup: 2
    - lines_out:
      - L910
      sources_out:
      - S8
      min_fault_a: 581.35
      floor_a: 399.32
      blind: false
      sGroup: 2
    - lines_out:
      - L910
      sources_out:
      - S3
      min_fault_a: 580.44
      floor_a: 427.0
      blind: false
      sGroup: 2
    - lines_out:
      - L1314
      sources_out:
      - S8
      min_fault_a: 523.54
      floor_a: 184.8
      blind: false
      sGroup: 3
    - lines_out:
      - L1314
      sources_out:
      - S1
      min_fault_a: 518.02
      floor_a: 132.08
      blind: false
      sGroup: 3
    - lines_out:
      - L1314
      sources_out:
      - S3
      min_fault_a: 515.58
      floor_a: 182.18
      blind: false
      sGroup: 3
    - lines_out:
      - L1314
      sources_out: []
      min_fault_a: 504.28
      floor_a: 134.23
      blind: false
      sGroup: 3
    - lines_out:
      - L1314
      sources_out:
      - S2
      min_fault_a: 504.08
      floor_a: 152.5
      blind: false
      sGroup: 3
    - lines_out:
      - L914
      sources_out:
      - S8
      min_fault_a: 489.35
      floor_a: 144.73
      blind: false
      sGroup: 3
    - lines_out:
      - L914
      sources_out:
      - S3
      min_fault_a: 485.31
      floor_a: 156.39
      blind: false
      sGroup: 3
    - lines_out:
      - L914
      sources_out:
      - S1
      min_fault_a: 483.82
      floor_a: 121.02
      blind: false
      sGroup: 3
    - lines_out:
      - L914
      sources_out:
      - S2
      min_fault_a: 473.59
      floor_a: 143.35
      blind: false
      sGroup: 3
    - lines_out:
      - L613
      sources_out:
      - S1
      min_fault_a: 473.21
      floor_a: 122.05
      blind: false
      sGroup: 3
    - lines_out:
      - L613
      sources_out:
      - S8
      min_fault_a: 471.36
      floor_a: 157.24
      blind: false
      sGroup: 3
    - lines_out:
      - L914
      sources_out: []
      min_fault_a: 469.95
      floor_a: 144.19
      blind: false
      sGroup: 3
    - lines_out:
      - L613
      sources_out:
      - S3
      min_fault_a: 467.94
      floor_a: 155.3
      blind: false
      sGroup: 3
    - lines_out:
      - L79
      sources_out:
      - S6
      min_fault_a: 466.21
      floor_a: 237.27
      blind: false
      sGroup: 3
    - lines_out:
      - L613
      sources_out: []
      min_fault_a: 461.57
      floor_a: 122.89
      blind: false
      sGroup: 3
    - lines_out:
      - L613
      sources_out:
      - S2
      min_fault_a: 460.89
      floor_a: 135.14
      blind: false
      sGroup: 3
    - lines_out:
      - L47
      sources_out:
      - S8
      min_fault_a: 454.53
      floor_a: 171.68
      blind: false
      sGroup: 4
    - lines_out:
      - L79
      sources_out:
      - S1
      min_fault_a: 453.57
      floor_a: 177.75
      blind: false
      sGroup: 4
    - lines_out:
      - L34
      sources_out:
      - S8
      min_fault_a: 451.98
      floor_a: 126.67
      blind: false
      sGroup: 4
    - lines_out:
      - L34
      sources_out:
      - S1
      min_fault_a: 451.91
      floor_a: 101.86
      blind: false
      sGroup: 4
    - lines_out:
      - L612
      sources_out:
      - S1
      min_fault_a: 451.58
      floor_a: 101.01
      blind: false
      sGroup: 4
    - lines_out:
      - L24
      sources_out:
      - S8
      min_fault_a: 451.48
      floor_a: 125.0
      blind: false
      sGroup: 4
    - lines_out:
      - L49
      sources_out:
      - S1
      min_fault_a: 451.43
      floor_a: 167.17
      blind: false
      sGroup: 4
    - lines_out:
      - L24
      sources_out:
      - S1
      min_fault_a: 451.32
      floor_a: 88.13
      blind: false
      sGroup: 4
    - lines_out:
      - L612
      sources_out:
      - S8
      min_fault_a: 450.98
      floor_a: 133.14
      blind: false
      sGroup: 4
    - lines_out:
      - L49
      sources_out:
      - S8
      min_fault_a: 450.87
      floor_a: 182.4
      blind: false
      sGroup: 4
    - lines_out:
      - L78
      sources_out:
      - S3
      min_fault_a: 450.39
      floor_a: 138.62
      blind: false
      sGroup: 4
    - lines_out:
      - L45
      sources_out:
      - S3
      min_fault_a: 450.3
      floor_a: 123.21
      blind: false
      sGroup: 4
    - lines_out:
      - L1213
      sources_out:
      - S1
      min_fault_a: 450.13
      floor_a: 81.91
      blind: false
      sGroup: 4
    - lines_out:
      - L45
      sources_out:
      - S8
      min_fault_a: 449.77
      floor_a: 116.61
      blind: false
      sGroup: 4
    - lines_out:
      - L1213
      sources_out:
      - S8
      min_fault_a: 449.32
      floor_a: 114.59
      blind: false
      sGroup: 4
    - lines_out:
      - L79
      sources_out:
      - S8
      min_fault_a: 448.11
      floor_a: 224.16
      blind: false
      sGroup: 4
    - lines_out:
      - L612
      sources_out:
      - S3
      min_fault_a: 447.78
      floor_a: 131.44
      blind: false
      sGroup: 4
    - lines_out:
      - L24
      sources_out:
      - S3
      min_fault_a: 447.54
      floor_a: 121.43
      blind: false
      sGroup: 4
    - lines_out: []
      sources_out:
      - S1
      min_fault_a: 446.93
      floor_a: 247.92
      blind: false
      sGroup: 4
    - lines_out:
      - L47
      sources_out:
      - S1
      min_fault_a: 446.83
      floor_a: 145.09
      blind: false
      sGroup: 4
    - lines_out:
      - L23
      sources_out:
      - S3
      min_fault_a: 446.78
      floor_a: 119.19
      blind: false
      sGroup: 4
    - lines_out:
      - L45
      sources_out:
      - S1
      min_fault_a: 446.74
      floor_a: 75.73
      blind: false
      sGroup: 4
    - lines_out:
      - L78
      sources_out:
      - S2
      min_fault_a: 446.68
      floor_a: 120.62
      blind: false
      sGroup: 4
    - lines_out:
      - L79
      sources_out:
      - S3
      min_fault_a: 446.63
      floor_a: 232.67
      blind: false
      sGroup: 4
    - lines_out:
      - L1213
      sources_out:
      - S3
      min_fault_a: 446.1
      floor_a: 113.0
      blind: false
      sGroup: 4
    - lines_out:
      - L12
      sources_out:
      - S8
      min_fault_a: 445.68
      floor_a: 109.81
      blind: false
      sGroup: 4
    - lines_out:
      - L47
      sources_out:
      - S6
      min_fault_a: 445.67
      floor_a: 174.75
      blind: false
      sGroup: 4
    - lines_out:
      - L78
      sources_out: []
      min_fault_a: 445.64
      floor_a: 109.4
      blind: false
      sGroup: 4
    - lines_out:
      - L78
      sources_out:
      - S8
      min_fault_a: 445.64
      floor_a: 109.4
      blind: false
      sGroup: 4
    - lines_out: []
      sources_out:
      - S8
      min_fault_a: 445.64
      floor_a: 256.17
      blind: false
      sGroup: 4
    - lines_out:
      - L12
      sources_out:
      - S1
      min_fault_a: 444.73
      floor_a: 74.34
      blind: false
      sGroup: 4
    - lines_out:
      - L15
      sources_out:
      - S1
      min_fault_a: 444.72
      floor_a: 74.34
      blind: false
      sGroup: 4
    - lines_out:
      - L79
      sources_out:
      - S2
      min_fault_a: 444.17
      floor_a: 221.44
      blind: false
      sGroup: 4
    - lines_out:
      - L79
      sources_out: []
      min_fault_a: 444.02
      floor_a: 213.81
      blind: false
      sGroup: 4
    - lines_out:
      - L23
      sources_out:
      - S8
      min_fault_a: 443.61
      floor_a: 104.14
      blind: false
      sGroup: 4
    - lines_out:
      - L23
      sources_out:
      - S1
      min_fault_a: 443.42
      floor_a: 76.31
      blind: false
      sGroup: 4
    - lines_out:
      - L49
      sources_out:
      - S3
      min_fault_a: 442.57
      floor_a: 196.9
      blind: false
      sGroup: 4
    - lines_out:
      - L612
      sources_out: []
      min_fault_a: 442.5
      floor_a: 101.98
      blind: false
      sGroup: 4
    - lines_out: []
      sources_out:
      - S3
      min_fault_a: 442.48
      floor_a: 255.17
      blind: false
      sGroup: 4
    - lines_out:
      - L56
      sources_out:
      - S1
      min_fault_a: 442.14
      floor_a: 83.55
      blind: false
      sGroup: 4
    - lines_out:
      - L34
      sources_out:
      - S3
      min_fault_a: 441.7
      floor_a: 106.11
      blind: false
      sGroup: 4
    - lines_out:
      - L612
      sources_out:
      - S2
      min_fault_a: 441.58
      floor_a: 113.14
      blind: false
      sGroup: 4
    - lines_out:
      - L34
      sources_out:
      - S2
      min_fault_a: 441.45
      floor_a: 103.32
      blind: false
      sGroup: 4
    - lines_out:
      - L12
      sources_out:
      - S3
      min_fault_a: 441.35
      floor_a: 118.75
      blind: false
      sGroup: 4
    - lines_out:
      - L1213
      sources_out: []
      min_fault_a: 441.15
      floor_a: 83.26
      blind: false
      sGroup: 4
    - lines_out:
      - L34
      sources_out: []
      min_fault_a: 441.06
      floor_a: 96.23
      blind: false
      sGroup: 4
    - lines_out:
      - L25
      sources_out:
      - S1
      min_fault_a: 440.85
      floor_a: 67.43
      blind: false
      sGroup: 4
    - lines_out:
      - L49
      sources_out:
      - S2
      min_fault_a: 440.0
      floor_a: 178.06
      blind: false
      sGroup: 4
    - lines_out:
      - L1213
      sources_out:
      - S2
      min_fault_a: 439.93
      floor_a: 94.6
      blind: false
      sGroup: 4
    - lines_out:
      - L49
      sources_out: []
      min_fault_a: 439.68
      floor_a: 176.76
      blind: false
      sGroup: 4
    - lines_out:
      - L25
      sources_out:
      - S8
      min_fault_a: 439.36
      floor_a: 98.11
      blind: false
      sGroup: 4
    - lines_out:
      - L25
      sources_out:
      - S3
      min_fault_a: 439.33
      floor_a: 102.38
      blind: false
      sGroup: 4
    - lines_out:
      - L47
      sources_out:
      - S3
      min_fault_a: 439.08
      floor_a: 175.45
      blind: false
      sGroup: 4
    - lines_out:
      - L24
      sources_out: []
      min_fault_a: 439.05
      floor_a: 98.03
      blind: false
      sGroup: 4
    - lines_out:
      - L45
      sources_out:
      - S2
      min_fault_a: 438.6
      floor_a: 92.68
      blind: false
      sGroup: 4
    - lines_out:
      - L24
      sources_out:
      - S2
      min_fault_a: 438.28
      floor_a: 103.33
      blind: false
      sGroup: 4
    - lines_out:
      - L15
      sources_out:
      - S8
      min_fault_a: 438.02
      floor_a: 102.51
      blind: false
      sGroup: 4
    - lines_out:
      - L12
      sources_out:
      - S2
      min_fault_a: 437.47
      floor_a: 98.48
      blind: false
      sGroup: 4
    - lines_out:
      - L12
      sources_out: []
      min_fault_a: 437.44
      floor_a: 73.48
      blind: false
      sGroup: 4
    - lines_out:
      - L45
      sources_out: []
      min_fault_a: 436.74
      floor_a: 74.77
      blind: false
      sGroup: 4
    - lines_out: []
      sources_out:
      - S2
      min_fault_a: 436.71
      floor_a: 245.49
      blind: false
      sGroup: 4
    - lines_out:
      - L56
      sources_out: []
      min_fault_a: 436.61
      floor_a: 93.66
      blind: false
      sGroup: 4
    - lines_out: []
      sources_out: []
      min_fault_a: 435.78
      floor_a: 242.88
      blind: false
      sGroup: 4
    - lines_out:
      - L25
      sources_out:
      - S2
      min_fault_a: 435.1
      floor_a: 87.51
      blind: false
      sGroup: 4
    - lines_out:
      - L47
      sources_out: []
      min_fault_a: 434.98
      floor_a: 164.82
      blind: false
      sGroup: 4
    - lines_out:
      - L47
      sources_out:
      - S2
      min_fault_a: 434.82
      floor_a: 169.33
      blind: false
      sGroup: 4
    - lines_out:
      - L56
      sources_out:
      - S2
      min_fault_a: 434.74
      floor_a: 99.01
      blind: false
      sGroup: 4
    - lines_out:
      - L15
      sources_out: []
      min_fault_a: 434.32
      floor_a: 78.33
      blind: false
      sGroup: 4
    - lines_out:
      - L56
      sources_out:
      - S8
      min_fault_a: 434.06
      floor_a: 100.97
      blind: false
      sGroup: 4
    - lines_out:
      - L56
      sources_out:
      - S3
      min_fault_a: 433.22
      floor_a: 103.47
      blind: false
      sGroup: 4
    - lines_out:
      - L23
      sources_out:
      - S2
      min_fault_a: 433.19
      floor_a: 81.27
      blind: false
      sGroup: 4
    - lines_out:
      - L23
      sources_out: []
      min_fault_a: 432.98
      floor_a: 72.27
      blind: false
      sGroup: 4
    - lines_out:
      - L25
      sources_out: []
      min_fault_a: 429.76
      floor_a: 68.7
      blind: false
      sGroup: 4
    - lines_out:
      - L15
      sources_out:
      - S2
      min_fault_a: 427.4
      floor_a: 81.73
      blind: false
      sGroup: 4
    - lines_out:
      - L15
      sources_out:
      - S3
      min_fault_a: 427.07
      floor_a: 95.77
      blind: false
      sGroup: 4
    - lines_out:
      - L78
      sources_out:
      - S1
      min_fault_a: 424.61
      floor_a: 113.28
      blind: false
      sGroup: 4
    - lines_out:
      - L78
      sources_out:
      - S6
      min_fault_a: 422.7
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L45
      sources_out:
      - S6
      min_fault_a: 415.67
      floor_a: 90.98
      blind: false
      sGroup: 4
    - lines_out:
      - L1314
      sources_out:
      - S6
      min_fault_a: 410.85
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L49
      sources_out:
      - S6
      min_fault_a: 410.35
      floor_a: 199.74
      blind: false
      sGroup: 4
    - lines_out:
      - L24
      sources_out:
      - S6
      min_fault_a: 406.27
      floor_a: 91.88
      blind: false
      sGroup: 4
    - lines_out:
      - L34
      sources_out:
      - S6
      min_fault_a: 400.46
      floor_a: 102.43
      blind: false
      sGroup: 4
    - lines_out:
      - L914
      sources_out:
      - S6
      min_fault_a: 399.35
      floor_a: 155.08
      blind: false
      sGroup: 4
    - lines_out:
      - L613
      sources_out:
      - S6
      min_fault_a: 398.33
      floor_a: 73.69
      blind: false
      sGroup: 4
    - lines_out:
      - L612
      sources_out:
      - S6
      min_fault_a: 394.55
      floor_a: 58.46
      blind: false
      sGroup: 4
    - lines_out:
      - L1213
      sources_out:
      - S6
      min_fault_a: 394.42
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out: []
      sources_out:
      - S6
      min_fault_a: 392.83
      floor_a: 236.97
      blind: false
      sGroup: 4
    - lines_out:
      - L23
      sources_out:
      - S6
      min_fault_a: 387.07
      floor_a: 64.31
      blind: false
      sGroup: 4
    - lines_out:
      - L25
      sources_out:
      - S6
      min_fault_a: 382.69
      floor_a: 61.15
      blind: false
      sGroup: 5
    - lines_out:
      - L12
      sources_out:
      - S6
      min_fault_a: 376.66
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L15
      sources_out:
      - S6
      min_fault_a: 309.63
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L56
      sources_out:
      - S6
      min_fault_a: 152.98
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L611
      sources_out:
      - S1
      min_fault_a: 78.09
      floor_a: 50.0
      blind: true
      sGroup: 7
    - lines_out:
      - L611
      sources_out: []
      min_fault_a: 76.39
      floor_a: 50.0
      blind: true
      sGroup: 7
    - lines_out:
      - L611
      sources_out:
      - S2
      min_fault_a: 75.62
      floor_a: 50.0
      blind: true
      sGroup: 7
    - lines_out:
      - L611
      sources_out:
      - S8
      min_fault_a: 75.44
      floor_a: 50.0
      blind: true
      sGroup: 7
    - lines_out:
      - L611
      sources_out:
      - S3
      min_fault_a: 75.04
      floor_a: 50.0
      blind: true
      sGroup: 7
    - lines_out:
      - L611
      sources_out:
      - S6
      min_fault_a: 74.2
      floor_a: 50.0
      blind: true
      sGroup: 7
  R116:
    relay: R116
    width_a: 50.0
    groups:
    - sGroup: 1
      lower_a: 471.64
      upper_a: 521.64
      StrVal: 235.82
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 2
      lower_a: 421.64
      upper_a: 471.64
      StrVal: 210.82
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 3
      lower_a: 371.64
      upper_a: 421.64
      StrVal: 202.52
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 4
      lower_a: 321.64
      upper_a: 371.64
      StrVal: 160.82
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 5
      lower_a: 271.64
      upper_a: 321.64
      StrVal: 197.07
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 6
      lower_a: 221.64
      upper_a: 271.64
      StrVal: 210.78
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 7
      lower_a: 171.64
      upper_a: 221.64
      StrVal: 170.19
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 8
      lower_a: 71.64
      upper_a: 121.64
      StrVal: 50.0
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 9
      lower_a: 90.02
      upper_a: 140.01999999999998
      StrVal: 90.02
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 10
      lower_a: 173.78
      upper_a: 223.78
      StrVal: 173.78
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 11
      lower_a: 251.42
      upper_a: 301.41999999999996
      StrVal: 251.42
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 12
      lower_a: 282.77
      upper_a: 332.77
      StrVal: 282.77
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 13
      lower_a: 347.62
      upper_a: 397.62
      StrVal: 347.62
      TmMult: 0.025
      curve: standard inverse/IEC
    selection:
    - lines_out:
      - L1314
      sources_out:
      - S6
      min_fault_a: 521.64
      floor_a: 50.34
      blind: false
      sGroup: 1
    - lines_out:
      - L914
      sources_out:
      - S6
      min_fault_a: 520.83
      floor_a: 50.0
      blind: false
      sGroup: 1
    - lines_out:
      - L1314
      sources_out: []
      min_fault_a: 426.72
      floor_a: 50.0
      blind: false
      sGroup: 2
    - lines_out:
      - L914
      sources_out: []
      min_fault_a: 424.23
      floor_a: 50.0
      blind: false
      sGroup: 2
    - lines_out:
      - L56
      sources_out:
      - S6
      min_fault_a: 379.11
      floor_a: 202.52
      blind: false
      sGroup: 3
    - lines_out:
      - L1314
      sources_out:
      - S2
      min_fault_a: 374.62
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out:
      - L914
      sources_out:
      - S8
      min_fault_a: 365.35
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L914
      sources_out:
      - S2
      min_fault_a: 363.38
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L914
      sources_out:
      - S1
      min_fault_a: 355.82
      floor_a: 80.39
      blind: false
      sGroup: 4
    - lines_out:
      - L1314
      sources_out:
      - S8
      min_fault_a: 349.86
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L1314
      sources_out:
      - S1
      min_fault_a: 342.83
      floor_a: 64.63
      blind: false
      sGroup: 4
    - lines_out:
      - L914
      sources_out:
      - S3
      min_fault_a: 329.93
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L1314
      sources_out:
      - S3
      min_fault_a: 324.01
      floor_a: 52.49
      blind: false
      sGroup: 4
    - lines_out:
      - L613
      sources_out:
      - S6
      min_fault_a: 316.73
      floor_a: 282.77
      blind: true
      sGroup: 12
    - lines_out:
      - L56
      sources_out:
      - S8
      min_fault_a: 292.61
      floor_a: 197.07
      blind: false
      sGroup: 5
    - lines_out:
      - L612
      sources_out:
      - S6
      min_fault_a: 290.99
      floor_a: 347.62
      blind: true
      sGroup: 13
    - lines_out:
      - L1213
      sources_out:
      - S6
      min_fault_a: 290.75
      floor_a: 176.44
      blind: false
      sGroup: 5
    - lines_out:
      - L45
      sources_out:
      - S6
      min_fault_a: 290.12
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L25
      sources_out:
      - S6
      min_fault_a: 288.45
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L78
      sources_out:
      - S6
      min_fault_a: 286.33
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L47
      sources_out:
      - S6
      min_fault_a: 284.93
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L23
      sources_out:
      - S6
      min_fault_a: 282.96
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L15
      sources_out:
      - S6
      min_fault_a: 281.46
      floor_a: 68.62
      blind: false
      sGroup: 5
    - lines_out: []
      sources_out:
      - S6
      min_fault_a: 281.17
      floor_a: 184.19
      blind: false
      sGroup: 5
    - lines_out:
      - L12
      sources_out:
      - S6
      min_fault_a: 274.4
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L24
      sources_out:
      - S6
      min_fault_a: 265.05
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L34
      sources_out:
      - S6
      min_fault_a: 264.25
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L613
      sources_out:
      - S8
      min_fault_a: 258.23
      floor_a: 210.78
      blind: false
      sGroup: 6
    - lines_out:
      - L79
      sources_out:
      - S6
      min_fault_a: 257.3
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L56
      sources_out: []
      min_fault_a: 256.16
      floor_a: 203.76
      blind: false
      sGroup: 6
    - lines_out:
      - L56
      sources_out:
      - S1
      min_fault_a: 256.11
      floor_a: 155.87
      blind: false
      sGroup: 6
    - lines_out:
      - L613
      sources_out: []
      min_fault_a: 248.43
      floor_a: 209.72
      blind: false
      sGroup: 6
    - lines_out:
      - L49
      sources_out:
      - S6
      min_fault_a: 246.0
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L613
      sources_out:
      - S1
      min_fault_a: 245.18
      floor_a: 171.73
      blind: false
      sGroup: 6
    - lines_out:
      - L25
      sources_out:
      - S8
      min_fault_a: 244.09
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L56
      sources_out:
      - S2
      min_fault_a: 242.77
      floor_a: 197.6
      blind: false
      sGroup: 6
    - lines_out:
      - L47
      sources_out: []
      min_fault_a: 240.48
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L1213
      sources_out:
      - S8
      min_fault_a: 239.47
      floor_a: 159.98
      blind: false
      sGroup: 6
    - lines_out:
      - L45
      sources_out:
      - S1
      min_fault_a: 239.19
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L612
      sources_out:
      - S8
      min_fault_a: 237.57
      floor_a: 227.44
      blind: true
      sGroup: 1
    - lines_out:
      - L45
      sources_out: []
      min_fault_a: 237.26
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L47
      sources_out:
      - S1
      min_fault_a: 233.07
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L613
      sources_out:
      - S2
      min_fault_a: 232.78
      floor_a: 205.29
      blind: false
      sGroup: 6
    - lines_out:
      - L23
      sources_out:
      - S8
      min_fault_a: 231.73
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L1213
      sources_out:
      - S1
      min_fault_a: 230.63
      floor_a: 152.45
      blind: false
      sGroup: 6
    - lines_out:
      - L56
      sources_out:
      - S3
      min_fault_a: 230.29
      floor_a: 200.73
      blind: false
      sGroup: 6
    - lines_out:
      - L47
      sources_out:
      - S2
      min_fault_a: 230.25
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L612
      sources_out: []
      min_fault_a: 229.18
      floor_a: 226.65
      blind: true
      sGroup: 1
    - lines_out:
      - L78
      sources_out: []
      min_fault_a: 229.0
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L78
      sources_out:
      - S8
      min_fault_a: 229.0
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out: []
      sources_out:
      - S8
      min_fault_a: 229.0
      floor_a: 160.5
      blind: false
      sGroup: 6
    - lines_out:
      - L1213
      sources_out: []
      min_fault_a: 228.89
      floor_a: 163.28
      blind: false
      sGroup: 6
    - lines_out:
      - L612
      sources_out:
      - S1
      min_fault_a: 228.76
      floor_a: 184.73
      blind: false
      sGroup: 6
    - lines_out:
      - L23
      sources_out:
      - S1
      min_fault_a: 227.07
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L25
      sources_out:
      - S1
      min_fault_a: 226.52
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L45
      sources_out:
      - S8
      min_fault_a: 226.39
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L25
      sources_out: []
      min_fault_a: 226.26
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L12
      sources_out: []
      min_fault_a: 226.23
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L23
      sources_out: []
      min_fault_a: 226.16
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out: []
      sources_out:
      - S1
      min_fault_a: 224.33
      floor_a: 182.25
      blind: false
      sGroup: 6
    - lines_out:
      - L12
      sources_out:
      - S1
      min_fault_a: 224.29
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L15
      sources_out:
      - S1
      min_fault_a: 224.29
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out: []
      sources_out: []
      min_fault_a: 222.25
      floor_a: 180.61
      blind: false
      sGroup: 6
    - lines_out:
      - L45
      sources_out:
      - S2
      min_fault_a: 221.77
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L613
      sources_out:
      - S3
      min_fault_a: 221.35
      floor_a: 232.38
      blind: true
      sGroup: 1
    - lines_out:
      - L47
      sources_out:
      - S3
      min_fault_a: 218.39
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L15
      sources_out: []
      min_fault_a: 217.26
      floor_a: 86.98
      blind: false
      sGroup: 7
    - lines_out:
      - L1213
      sources_out:
      - S2
      min_fault_a: 216.77
      floor_a: 157.01
      blind: false
      sGroup: 7
    - lines_out:
      - L612
      sources_out:
      - S2
      min_fault_a: 216.76
      floor_a: 224.56
      blind: true
      sGroup: 1
    - lines_out:
      - L24
      sources_out:
      - S1
      min_fault_a: 215.76
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L23
      sources_out:
      - S2
      min_fault_a: 215.05
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L24
      sources_out: []
      min_fault_a: 212.66
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L25
      sources_out:
      - S2
      min_fault_a: 212.54
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L12
      sources_out:
      - S8
      min_fault_a: 212.12
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L79
      sources_out: []
      min_fault_a: 211.25
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L78
      sources_out:
      - S2
      min_fault_a: 210.84
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out: []
      sources_out:
      - S2
      min_fault_a: 210.83
      floor_a: 168.77
      blind: false
      sGroup: 7
    - lines_out:
      - L34
      sources_out:
      - S1
      min_fault_a: 208.54
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L34
      sources_out: []
      min_fault_a: 207.66
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L24
      sources_out:
      - S2
      min_fault_a: 206.9
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L15
      sources_out:
      - S2
      min_fault_a: 206.88
      floor_a: 75.51
      blind: false
      sGroup: 7
    - lines_out:
      - L47
      sources_out:
      - S8
      min_fault_a: 206.86
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L1213
      sources_out:
      - S3
      min_fault_a: 206.72
      floor_a: 173.78
      blind: true
      sGroup: 10
    - lines_out:
      - L612
      sources_out:
      - S3
      min_fault_a: 206.53
      floor_a: 251.42
      blind: true
      sGroup: 11
    - lines_out:
      - L45
      sources_out:
      - S3
      min_fault_a: 205.65
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L12
      sources_out:
      - S2
      min_fault_a: 203.85
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L25
      sources_out:
      - S3
      min_fault_a: 203.17
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out: []
      sources_out:
      - S3
      min_fault_a: 202.61
      floor_a: 170.19
      blind: false
      sGroup: 7
    - lines_out:
      - L79
      sources_out:
      - S2
      min_fault_a: 200.54
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L34
      sources_out:
      - S3
      min_fault_a: 198.86
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L15
      sources_out:
      - S3
      min_fault_a: 198.5
      floor_a: 61.47
      blind: false
      sGroup: 7
    - lines_out:
      - L15
      sources_out:
      - S8
      min_fault_a: 198.4
      floor_a: 60.42
      blind: false
      sGroup: 7
    - lines_out:
      - L49
      sources_out:
      - S1
      min_fault_a: 197.83
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L34
      sources_out:
      - S2
      min_fault_a: 197.24
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L23
      sources_out:
      - S3
      min_fault_a: 195.22
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L49
      sources_out: []
      min_fault_a: 194.46
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L12
      sources_out:
      - S3
      min_fault_a: 193.47
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L24
      sources_out:
      - S8
      min_fault_a: 192.9
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L24
      sources_out:
      - S3
      min_fault_a: 190.55
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L49
      sources_out:
      - S8
      min_fault_a: 190.46
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L34
      sources_out:
      - S8
      min_fault_a: 187.11
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L79
      sources_out:
      - S8
      min_fault_a: 186.89
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L49
      sources_out:
      - S2
      min_fault_a: 185.34
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L79
      sources_out:
      - S3
      min_fault_a: 181.77
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L78
      sources_out:
      - S1
      min_fault_a: 180.56
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L79
      sources_out:
      - S1
      min_fault_a: 180.46
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L78
      sources_out:
      - S3
      min_fault_a: 179.32
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L49
      sources_out:
      - S3
      min_fault_a: 178.62
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L1011
      sources_out:
      - S1
      min_fault_a: 79.54
      floor_a: 90.02
      blind: true
      sGroup: 9
    - lines_out:
      - L1011
      sources_out: []
      min_fault_a: 77.92
      floor_a: 50.0
      blind: false
      sGroup: 8
    - lines_out:
      - L1011
      sources_out:
      - S2
      min_fault_a: 77.23
      floor_a: 50.0
      blind: false
      sGroup: 8
    - lines_out:
      - L1011
      sources_out:
      - S8
      min_fault_a: 77.21
      floor_a: 50.0
      blind: false
      sGroup: 8
    - lines_out:
      - L1011
      sources_out:
      - S3
      min_fault_a: 76.8
      floor_a: 50.0
      blind: false
      sGroup: 8
    - lines_out:
      - L1011
      sources_out:
      - S6
      min_fault_a: 74.5
      floor_a: 50.0
      blind: false
      sGroup: 8
    - lines_out:
      - L910
      sources_out:
      - S1
      min_fault_a: 51.65
      floor_a: 50.0
      blind: true
      sGroup: 8
    - lines_out:
      - L910
      sources_out: []
      min_fault_a: 50.56
      floor_a: 50.0
      blind: true
      sGroup: 8
    - lines_out:
      - L910
      sources_out:
      - S2
      min_fault_a: 50.11
      floor_a: 50.0
      blind: true
      sGroup: 8
    - lines_out:
      - L910
      sources_out:
      - S8
      min_fault_a: 50.1
      floor_a: 50.0
      blind: true
      sGroup: 8
    - lines_out:
      - L910
      sources_out:
      - S3
      min_fault_a: 49.83
      floor_a: 50.0
      blind: true
      sGroup: 8
    - lines_out:
      - L910
      sources_out:
      - S6
      min_fault_a: 48.29
      floor_a: 50.0
      blind: true
      sGroup: 8
  R12:
    relay: R12
    width_a: 115.0
    groups:
    - sGroup: 1
      lower_a: 1069.3
      upper_a: 1184.3
      StrVal: 843.81
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 2
      lower_a: 954.3
      upper_a: 1069.3
      StrVal: 952.14
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 3
      lower_a: 839.3
      upper_a: 954.3
      StrVal: 821.78
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 4
      lower_a: 149.3
      upper_a: 264.3
      StrVal: 74.65
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 5
      lower_a: 52.27
      upper_a: 167.27
      StrVal: 52.27
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 6
      lower_a: 67.65
      upper_a: 182.65
      StrVal: 67.65
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 7
      lower_a: 255.61
      upper_a: 370.61
      StrVal: 255.61
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 8
      lower_a: 966.39
      upper_a: 1081.3899999999999
      StrVal: 966.39
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 9
      lower_a: 1100.27
      upper_a: 1215.27
      StrVal: 1100.27
      TmMult: 0.025
      curve: standard inverse/IEC
    selection:
    - lines_out:
      - L15
      sources_out:
      - S6
      min_fault_a: 1184.3
      floor_a: 843.14
      blind: false
      sGroup: 1
    - lines_out:
      - L15
      sources_out:
      - S3
      min_fault_a: 1140.75
      floor_a: 843.73
      blind: false
      sGroup: 1
    - lines_out:
      - L15
      sources_out:
      - S2
      min_fault_a: 1098.09
      floor_a: 843.81
      blind: false
      sGroup: 1
    - lines_out:
      - L78
      sources_out:
      - S3
      min_fault_a: 1061.19
      floor_a: 276.7
      blind: false
      sGroup: 2
    - lines_out:
      - L78
      sources_out:
      - S2
      min_fault_a: 1051.67
      floor_a: 235.52
      blind: false
      sGroup: 2
    - lines_out:
      - L78
      sources_out:
      - S6
      min_fault_a: 1046.0
      floor_a: 271.15
      blind: false
      sGroup: 2
    - lines_out:
      - L25
      sources_out:
      - S3
      min_fault_a: 1039.6
      floor_a: 935.21
      blind: false
      sGroup: 2
    - lines_out:
      - L45
      sources_out:
      - S3
      min_fault_a: 1037.08
      floor_a: 816.83
      blind: false
      sGroup: 2
    - lines_out:
      - L15
      sources_out:
      - S8
      min_fault_a: 1033.95
      floor_a: 844.05
      blind: false
      sGroup: 2
    - lines_out:
      - L34
      sources_out:
      - S3
      min_fault_a: 1032.3
      floor_a: 966.39
      blind: true
      sGroup: 8
    - lines_out:
      - L611
      sources_out:
      - S3
      min_fault_a: 1031.41
      floor_a: 771.32
      blind: false
      sGroup: 2
    - lines_out:
      - L23
      sources_out:
      - S2
      min_fault_a: 1030.46
      floor_a: 1097.91
      blind: true
      sGroup: 9
    - lines_out:
      - L1314
      sources_out:
      - S3
      min_fault_a: 1029.78
      floor_a: 781.47
      blind: false
      sGroup: 2
    - lines_out:
      - L47
      sources_out:
      - S3
      min_fault_a: 1029.55
      floor_a: 907.02
      blind: false
      sGroup: 2
    - lines_out:
      - L1011
      sources_out:
      - S3
      min_fault_a: 1028.98
      floor_a: 781.06
      blind: false
      sGroup: 2
    - lines_out:
      - L23
      sources_out:
      - S6
      min_fault_a: 1028.42
      floor_a: 1030.32
      blind: true
      sGroup: 9
    - lines_out:
      - L25
      sources_out:
      - S2
      min_fault_a: 1027.22
      floor_a: 952.14
      blind: false
      sGroup: 2
    - lines_out:
      - L613
      sources_out:
      - S3
      min_fault_a: 1027.06
      floor_a: 771.34
      blind: false
      sGroup: 2
    - lines_out:
      - L612
      sources_out:
      - S3
      min_fault_a: 1025.76
      floor_a: 763.7
      blind: false
      sGroup: 2
    - lines_out:
      - L914
      sources_out:
      - S3
      min_fault_a: 1025.61
      floor_a: 826.4
      blind: false
      sGroup: 2
    - lines_out:
      - L1213
      sources_out:
      - S3
      min_fault_a: 1025.53
      floor_a: 765.51
      blind: false
      sGroup: 2
    - lines_out: []
      sources_out:
      - S3
      min_fault_a: 1025.36
      floor_a: 965.68
      blind: true
      sGroup: 8
    - lines_out:
      - L49
      sources_out:
      - S3
      min_fault_a: 1024.6
      floor_a: 884.45
      blind: false
      sGroup: 2
    - lines_out:
      - L56
      sources_out:
      - S6
      min_fault_a: 1024.44
      floor_a: 784.25
      blind: false
      sGroup: 2
    - lines_out:
      - L910
      sources_out:
      - S3
      min_fault_a: 1024.25
      floor_a: 827.29
      blind: false
      sGroup: 2
    - lines_out:
      - L45
      sources_out:
      - S6
      min_fault_a: 1023.98
      floor_a: 812.44
      blind: false
      sGroup: 2
    - lines_out:
      - L24
      sources_out:
      - S3
      min_fault_a: 1023.94
      floor_a: 1036.43
      blind: true
      sGroup: 9
    - lines_out:
      - L79
      sources_out:
      - S3
      min_fault_a: 1022.24
      floor_a: 869.41
      blind: false
      sGroup: 2
    - lines_out:
      - L23
      sources_out:
      - S3
      min_fault_a: 1020.29
      floor_a: 1100.27
      blind: true
      sGroup: 9
    - lines_out:
      - L56
      sources_out:
      - S3
      min_fault_a: 1018.25
      floor_a: 760.6
      blind: false
      sGroup: 2
    - lines_out:
      - L611
      sources_out:
      - S2
      min_fault_a: 1018.2
      floor_a: 806.1
      blind: false
      sGroup: 2
    - lines_out:
      - L45
      sources_out:
      - S2
      min_fault_a: 1017.55
      floor_a: 842.31
      blind: false
      sGroup: 2
    - lines_out:
      - L24
      sources_out:
      - S2
      min_fault_a: 1017.42
      floor_a: 1048.66
      blind: true
      sGroup: 9
    - lines_out:
      - L611
      sources_out:
      - S6
      min_fault_a: 1016.58
      floor_a: 846.63
      blind: false
      sGroup: 2
    - lines_out:
      - L1314
      sources_out:
      - S2
      min_fault_a: 1016.32
      floor_a: 813.9
      blind: false
      sGroup: 2
    - lines_out:
      - L1011
      sources_out:
      - S2
      min_fault_a: 1015.7
      floor_a: 812.41
      blind: false
      sGroup: 2
    - lines_out:
      - L613
      sources_out:
      - S6
      min_fault_a: 1015.7
      floor_a: 844.79
      blind: false
      sGroup: 2
    - lines_out:
      - L612
      sources_out:
      - S6
      min_fault_a: 1015.34
      floor_a: 846.91
      blind: false
      sGroup: 2
    - lines_out: []
      sources_out:
      - S6
      min_fault_a: 1015.31
      floor_a: 928.22
      blind: false
      sGroup: 2
    - lines_out:
      - L1213
      sources_out:
      - S6
      min_fault_a: 1015.27
      floor_a: 850.72
      blind: false
      sGroup: 2
    - lines_out:
      - L47
      sources_out:
      - S2
      min_fault_a: 1014.89
      floor_a: 905.45
      blind: false
      sGroup: 2
    - lines_out:
      - L1011
      sources_out:
      - S6
      min_fault_a: 1014.87
      floor_a: 852.35
      blind: false
      sGroup: 2
    - lines_out:
      - L1314
      sources_out:
      - S6
      min_fault_a: 1014.73
      floor_a: 850.24
      blind: false
      sGroup: 2
    - lines_out:
      - L613
      sources_out:
      - S2
      min_fault_a: 1014.32
      floor_a: 804.36
      blind: false
      sGroup: 2
    - lines_out:
      - L47
      sources_out:
      - S6
      min_fault_a: 1014.01
      floor_a: 894.85
      blind: false
      sGroup: 2
    - lines_out:
      - L612
      sources_out:
      - S2
      min_fault_a: 1013.2
      floor_a: 796.37
      blind: false
      sGroup: 2
    - lines_out:
      - L1213
      sources_out:
      - S2
      min_fault_a: 1013.01
      floor_a: 795.26
      blind: false
      sGroup: 2
    - lines_out: []
      sources_out:
      - S2
      min_fault_a: 1012.8
      floor_a: 955.18
      blind: true
      sGroup: 8
    - lines_out:
      - L914
      sources_out:
      - S2
      min_fault_a: 1012.5
      floor_a: 839.22
      blind: false
      sGroup: 2
    - lines_out:
      - L49
      sources_out:
      - S2
      min_fault_a: 1011.7
      floor_a: 878.42
      blind: false
      sGroup: 2
    - lines_out:
      - L49
      sources_out:
      - S6
      min_fault_a: 1011.41
      floor_a: 884.33
      blind: false
      sGroup: 2
    - lines_out:
      - L914
      sources_out:
      - S6
      min_fault_a: 1011.32
      floor_a: 857.46
      blind: false
      sGroup: 2
    - lines_out:
      - L910
      sources_out:
      - S2
      min_fault_a: 1011.26
      floor_a: 839.16
      blind: false
      sGroup: 2
    - lines_out:
      - L910
      sources_out:
      - S6
      min_fault_a: 1010.78
      floor_a: 856.0
      blind: false
      sGroup: 2
    - lines_out:
      - L25
      sources_out:
      - S6
      min_fault_a: 1010.29
      floor_a: 918.82
      blind: false
      sGroup: 2
    - lines_out:
      - L79
      sources_out:
      - S6
      min_fault_a: 1008.69
      floor_a: 875.96
      blind: false
      sGroup: 2
    - lines_out:
      - L79
      sources_out:
      - S2
      min_fault_a: 1008.57
      floor_a: 864.14
      blind: false
      sGroup: 2
    - lines_out:
      - L24
      sources_out:
      - S6
      min_fault_a: 1006.69
      floor_a: 1003.72
      blind: true
      sGroup: 9
    - lines_out:
      - L56
      sources_out:
      - S2
      min_fault_a: 1005.81
      floor_a: 804.25
      blind: false
      sGroup: 2
    - lines_out:
      - L34
      sources_out:
      - S2
      min_fault_a: 1004.37
      floor_a: 957.49
      blind: true
      sGroup: 8
    - lines_out:
      - L34
      sources_out:
      - S6
      min_fault_a: 1001.04
      floor_a: 921.8
      blind: false
      sGroup: 2
    - lines_out:
      - L23
      sources_out:
      - S8
      min_fault_a: 970.57
      floor_a: 1074.23
      blind: true
      sGroup: 9
    - lines_out:
      - L611
      sources_out:
      - S8
      min_fault_a: 966.16
      floor_a: 827.04
      blind: false
      sGroup: 2
    - lines_out:
      - L45
      sources_out:
      - S8
      min_fault_a: 966.04
      floor_a: 848.01
      blind: false
      sGroup: 2
    - lines_out:
      - L1314
      sources_out:
      - S8
      min_fault_a: 964.33
      floor_a: 832.38
      blind: false
      sGroup: 2
    - lines_out:
      - L1011
      sources_out:
      - S8
      min_fault_a: 963.57
      floor_a: 831.08
      blind: false
      sGroup: 2
    - lines_out:
      - L613
      sources_out:
      - S8
      min_fault_a: 962.03
      floor_a: 826.5
      blind: false
      sGroup: 2
    - lines_out:
      - L612
      sources_out:
      - S8
      min_fault_a: 960.86
      floor_a: 819.67
      blind: false
      sGroup: 2
    - lines_out:
      - L1213
      sources_out:
      - S8
      min_fault_a: 960.59
      floor_a: 817.79
      blind: false
      sGroup: 2
    - lines_out:
      - L914
      sources_out:
      - S8
      min_fault_a: 960.43
      floor_a: 848.55
      blind: false
      sGroup: 2
    - lines_out:
      - L78
      sources_out: []
      min_fault_a: 960.27
      floor_a: 50.0
      blind: false
      sGroup: 2
    - lines_out:
      - L78
      sources_out:
      - S8
      min_fault_a: 960.27
      floor_a: 82.54
      blind: false
      sGroup: 2
    - lines_out: []
      sources_out:
      - S8
      min_fault_a: 960.27
      floor_a: 932.58
      blind: false
      sGroup: 2
    - lines_out:
      - L910
      sources_out:
      - S8
      min_fault_a: 959.1
      floor_a: 848.06
      blind: false
      sGroup: 2
    - lines_out:
      - L49
      sources_out:
      - S8
      min_fault_a: 958.25
      floor_a: 891.93
      blind: false
      sGroup: 2
    - lines_out:
      - L47
      sources_out:
      - S8
      min_fault_a: 957.69
      floor_a: 916.99
      blind: false
      sGroup: 2
    - lines_out:
      - L79
      sources_out:
      - S8
      min_fault_a: 957.5
      floor_a: 886.98
      blind: false
      sGroup: 2
    - lines_out:
      - L56
      sources_out:
      - S8
      min_fault_a: 957.08
      floor_a: 813.49
      blind: false
      sGroup: 2
    - lines_out:
      - L25
      sources_out:
      - S8
      min_fault_a: 955.92
      floor_a: 945.2
      blind: false
      sGroup: 2
    - lines_out:
      - L24
      sources_out:
      - S8
      min_fault_a: 951.57
      floor_a: 1041.12
      blind: true
      sGroup: 9
    - lines_out:
      - L15
      sources_out: []
      min_fault_a: 949.28
      floor_a: 844.05
      blind: true
      sGroup: 2
    - lines_out:
      - L34
      sources_out:
      - S8
      min_fault_a: 947.4
      floor_a: 934.03
      blind: true
      sGroup: 2
    - lines_out:
      - L23
      sources_out: []
      min_fault_a: 928.99
      floor_a: 1079.54
      blind: true
      sGroup: 9
    - lines_out:
      - L611
      sources_out: []
      min_fault_a: 920.77
      floor_a: 814.65
      blind: false
      sGroup: 3
    - lines_out:
      - L1314
      sources_out: []
      min_fault_a: 918.64
      floor_a: 821.78
      blind: false
      sGroup: 3
    - lines_out:
      - L1011
      sources_out: []
      min_fault_a: 918.2
      floor_a: 818.95
      blind: false
      sGroup: 3
    - lines_out:
      - L613
      sources_out: []
      min_fault_a: 917.33
      floor_a: 815.23
      blind: false
      sGroup: 3
    - lines_out:
      - L47
      sources_out: []
      min_fault_a: 916.83
      floor_a: 912.07
      blind: true
      sGroup: 2
    - lines_out:
      - L612
      sources_out: []
      min_fault_a: 916.28
      floor_a: 807.71
      blind: false
      sGroup: 3
    - lines_out:
      - L45
      sources_out: []
      min_fault_a: 916.26
      floor_a: 865.32
      blind: true
      sGroup: 2
    - lines_out:
      - L1213
      sources_out: []
      min_fault_a: 916.07
      floor_a: 805.67
      blind: false
      sGroup: 3
    - lines_out: []
      sources_out: []
      min_fault_a: 915.83
      floor_a: 932.15
      blind: true
      sGroup: 2
    - lines_out:
      - L914
      sources_out: []
      min_fault_a: 914.85
      floor_a: 845.16
      blind: true
      sGroup: 2
    - lines_out:
      - L49
      sources_out: []
      min_fault_a: 914.16
      floor_a: 882.22
      blind: true
      sGroup: 2
    - lines_out:
      - L910
      sources_out: []
      min_fault_a: 913.78
      floor_a: 844.83
      blind: true
      sGroup: 2
    - lines_out:
      - L24
      sources_out: []
      min_fault_a: 912.94
      floor_a: 1059.73
      blind: true
      sGroup: 9
    - lines_out:
      - L25
      sources_out: []
      min_fault_a: 911.89
      floor_a: 956.52
      blind: true
      sGroup: 8
    - lines_out:
      - L79
      sources_out: []
      min_fault_a: 910.89
      floor_a: 877.44
      blind: true
      sGroup: 2
    - lines_out:
      - L56
      sources_out: []
      min_fault_a: 910.82
      floor_a: 812.89
      blind: false
      sGroup: 3
    - lines_out:
      - L34
      sources_out: []
      min_fault_a: 905.46
      floor_a: 941.14
      blind: true
      sGroup: 2
    - lines_out:
      - L25
      sources_out:
      - S1
      min_fault_a: 178.76
      floor_a: 64.42
      blind: false
      sGroup: 4
    - lines_out:
      - L24
      sources_out:
      - S1
      min_fault_a: 145.68
      floor_a: 52.27
      blind: true
      sGroup: 5
    - lines_out:
      - L23
      sources_out:
      - S1
      min_fault_a: 140.69
      floor_a: 67.65
      blind: true
      sGroup: 6
    - lines_out:
      - L611
      sources_out:
      - S1
      min_fault_a: 118.88
      floor_a: 50.0
      blind: true
      sGroup: 5
    - lines_out:
      - L1314
      sources_out:
      - S1
      min_fault_a: 117.85
      floor_a: 50.0
      blind: true
      sGroup: 5
    - lines_out:
      - L1011
      sources_out:
      - S1
      min_fault_a: 117.27
      floor_a: 50.0
      blind: true
      sGroup: 5
    - lines_out:
      - L613
      sources_out:
      - S1
      min_fault_a: 115.34
      floor_a: 50.0
      blind: true
      sGroup: 5
    - lines_out:
      - L1213
      sources_out:
      - S1
      min_fault_a: 114.15
      floor_a: 50.0
      blind: true
      sGroup: 5
    - lines_out: []
      sources_out:
      - S1
      min_fault_a: 113.93
      floor_a: 50.0
      blind: true
      sGroup: 5
    - lines_out:
      - L612
      sources_out:
      - S1
      min_fault_a: 113.87
      floor_a: 50.0
      blind: true
      sGroup: 5
    - lines_out:
      - L914
      sources_out:
      - S1
      min_fault_a: 113.57
      floor_a: 50.0
      blind: true
      sGroup: 5
    - lines_out:
      - L49
      sources_out:
      - S1
      min_fault_a: 112.46
      floor_a: 50.0
      blind: true
      sGroup: 5
    - lines_out:
      - L910
      sources_out:
      - S1
      min_fault_a: 112.37
      floor_a: 50.0
      blind: true
      sGroup: 5
    - lines_out:
      - L47
      sources_out:
      - S1
      min_fault_a: 110.13
      floor_a: 50.0
      blind: true
      sGroup: 5
    - lines_out:
      - L79
      sources_out:
      - S1
      min_fault_a: 109.93
      floor_a: 50.0
      blind: true
      sGroup: 5
    - lines_out:
      - L34
      sources_out:
      - S1
      min_fault_a: 102.66
      floor_a: 50.0
      blind: true
      sGroup: 5
    - lines_out:
      - L45
      sources_out:
      - S1
      min_fault_a: 97.84
      floor_a: 50.0
      blind: true
      sGroup: 5
    - lines_out:
      - L78
      sources_out:
      - S1
      min_fault_a: 94.97
      floor_a: 50.0
      blind: true
      sGroup: 5
    - lines_out:
      - L56
      sources_out:
      - S1
      min_fault_a: 55.79
      floor_a: 50.0
      blind: true
      sGroup: 5
    - lines_out:
      - L15
      sources_out:
      - S1
      min_fault_a: 6.03
      floor_a: 255.61
      blind: true
      sGroup: 7
  R1213:
    relay: R1213
    width_a: 45.0
    groups:
    - sGroup: 1
      lower_a: 442.45
      upper_a: 487.45
      StrVal: 221.23
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 2
      lower_a: 352.45
      upper_a: 397.45
      StrVal: 176.23
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 3
      lower_a: 307.45
      upper_a: 352.45
      StrVal: 253.93
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 4
      lower_a: 262.45
      upper_a: 307.45
      StrVal: 248.58
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 5
      lower_a: 217.45
      upper_a: 262.45
      StrVal: 159.0
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 6
      lower_a: 172.45
      upper_a: 217.45
      StrVal: 86.23
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 7
      lower_a: 82.45
      upper_a: 127.45
      StrVal: 50.0
      TmMult: 0.025
      curve: standard inverse/IEC
    selection:
    - lines_out:
      - L613
      sources_out:
      - S6
      min_fault_a: 487.45
      floor_a: 102.25
      blind: false
      sGroup: 1
    - lines_out:
      - L613
      sources_out:
      - S1
      min_fault_a: 485.97
      floor_a: 165.75
      blind: false
      sGroup: 1
    - lines_out:
      - L613
      sources_out:
      - S8
      min_fault_a: 479.48
      floor_a: 189.78
      blind: false
      sGroup: 1
    - lines_out:
      - L613
      sources_out:
      - S3
      min_fault_a: 476.02
      floor_a: 187.95
      blind: false
      sGroup: 1
    - lines_out:
      - L613
      sources_out: []
      min_fault_a: 475.33
      floor_a: 164.82
      blind: false
      sGroup: 1
    - lines_out:
      - L613
      sources_out:
      - S2
      min_fault_a: 471.78
      floor_a: 173.31
      blind: false
      sGroup: 1
    - lines_out:
      - L914
      sources_out:
      - S6
      min_fault_a: 360.32
      floor_a: 159.26
      blind: false
      sGroup: 2
    - lines_out:
      - L1314
      sources_out:
      - S6
      min_fault_a: 343.74
      floor_a: 253.93
      blind: false
      sGroup: 3
    - lines_out:
      - L914
      sources_out: []
      min_fault_a: 296.41
      floor_a: 143.15
      blind: false
      sGroup: 4
    - lines_out:
      - L914
      sources_out:
      - S2
      min_fault_a: 286.22
      floor_a: 147.31
      blind: false
      sGroup: 4
    - lines_out:
      - L1314
      sources_out: []
      min_fault_a: 281.9
      floor_a: 230.53
      blind: false
      sGroup: 4
    - lines_out:
      - L914
      sources_out:
      - S3
      min_fault_a: 280.42
      floor_a: 158.36
      blind: false
      sGroup: 4
    - lines_out:
      - L611
      sources_out:
      - S8
      min_fault_a: 277.62
      floor_a: 100.57
      blind: false
      sGroup: 4
    - lines_out:
      - L611
      sources_out:
      - S1
      min_fault_a: 277.23
      floor_a: 83.38
      blind: false
      sGroup: 4
    - lines_out:
      - L914
      sources_out:
      - S8
      min_fault_a: 276.51
      floor_a: 148.08
      blind: false
      sGroup: 4
    - lines_out:
      - L611
      sources_out:
      - S3
      min_fault_a: 275.67
      floor_a: 99.44
      blind: false
      sGroup: 4
    - lines_out:
      - L1314
      sources_out:
      - S2
      min_fault_a: 273.02
      floor_a: 233.21
      blind: false
      sGroup: 4
    - lines_out:
      - L611
      sources_out:
      - S2
      min_fault_a: 272.21
      floor_a: 89.35
      blind: false
      sGroup: 4
    - lines_out:
      - L611
      sources_out: []
      min_fault_a: 271.58
      floor_a: 83.34
      blind: false
      sGroup: 4
    - lines_out:
      - L1314
      sources_out:
      - S3
      min_fault_a: 269.28
      floor_a: 248.58
      blind: false
      sGroup: 4
    - lines_out:
      - L79
      sources_out:
      - S6
      min_fault_a: 267.5
      floor_a: 89.03
      blind: false
      sGroup: 4
    - lines_out:
      - L914
      sources_out:
      - S1
      min_fault_a: 267.45
      floor_a: 113.1
      blind: false
      sGroup: 4
    - lines_out:
      - L1011
      sources_out:
      - S8
      min_fault_a: 267.06
      floor_a: 64.27
      blind: false
      sGroup: 4
    - lines_out:
      - L1011
      sources_out:
      - S1
      min_fault_a: 266.26
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L1314
      sources_out:
      - S8
      min_fault_a: 265.37
      floor_a: 229.49
      blind: false
      sGroup: 4
    - lines_out:
      - L79
      sources_out:
      - S1
      min_fault_a: 263.53
      floor_a: 67.67
      blind: false
      sGroup: 4
    - lines_out:
      - L1011
      sources_out:
      - S3
      min_fault_a: 261.82
      floor_a: 63.37
      blind: false
      sGroup: 5
    - lines_out:
      - L1011
      sources_out:
      - S2
      min_fault_a: 261.65
      floor_a: 53.04
      blind: false
      sGroup: 5
    - lines_out:
      - L1011
      sources_out: []
      min_fault_a: 260.97
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L49
      sources_out:
      - S1
      min_fault_a: 259.81
      floor_a: 64.02
      blind: false
      sGroup: 5
    - lines_out:
      - L24
      sources_out:
      - S1
      min_fault_a: 259.42
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L34
      sources_out:
      - S1
      min_fault_a: 259.38
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L47
      sources_out:
      - S6
      min_fault_a: 258.86
      floor_a: 65.47
      blind: false
      sGroup: 5
    - lines_out: []
      sources_out:
      - S1
      min_fault_a: 257.79
      floor_a: 155.9
      blind: false
      sGroup: 5
    - lines_out:
      - L47
      sources_out:
      - S1
      min_fault_a: 257.78
      floor_a: 55.3
      blind: false
      sGroup: 5
    - lines_out:
      - L79
      sources_out: []
      min_fault_a: 257.49
      floor_a: 80.61
      blind: false
      sGroup: 5
    - lines_out:
      - L45
      sources_out:
      - S1
      min_fault_a: 257.31
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L12
      sources_out:
      - S1
      min_fault_a: 256.94
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L15
      sources_out:
      - S1
      min_fault_a: 256.94
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L23
      sources_out:
      - S1
      min_fault_a: 256.36
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L45
      sources_out:
      - S8
      min_fault_a: 256.31
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L56
      sources_out:
      - S1
      min_fault_a: 256.2
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L25
      sources_out:
      - S1
      min_fault_a: 255.43
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L78
      sources_out: []
      min_fault_a: 255.1
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L78
      sources_out:
      - S8
      min_fault_a: 255.1
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out: []
      sources_out:
      - S8
      min_fault_a: 255.1
      floor_a: 157.37
      blind: false
      sGroup: 5
    - lines_out:
      - L12
      sources_out:
      - S8
      min_fault_a: 255.08
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L47
      sources_out:
      - S8
      min_fault_a: 254.88
      floor_a: 64.28
      blind: false
      sGroup: 5
    - lines_out:
      - L79
      sources_out:
      - S8
      min_fault_a: 254.87
      floor_a: 84.39
      blind: false
      sGroup: 5
    - lines_out:
      - L23
      sources_out:
      - S8
      min_fault_a: 254.43
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L79
      sources_out:
      - S3
      min_fault_a: 254.41
      floor_a: 87.52
      blind: false
      sGroup: 5
    - lines_out:
      - L34
      sources_out: []
      min_fault_a: 254.02
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L49
      sources_out: []
      min_fault_a: 254.0
      floor_a: 66.46
      blind: false
      sGroup: 5
    - lines_out:
      - L49
      sources_out:
      - S8
      min_fault_a: 253.89
      floor_a: 68.67
      blind: false
      sGroup: 5
    - lines_out:
      - L34
      sources_out:
      - S8
      min_fault_a: 253.81
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L24
      sources_out:
      - S8
      min_fault_a: 253.66
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L24
      sources_out: []
      min_fault_a: 253.38
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L79
      sources_out:
      - S2
      min_fault_a: 253.32
      floor_a: 83.33
      blind: false
      sGroup: 5
    - lines_out:
      - L78
      sources_out:
      - S3
      min_fault_a: 252.93
      floor_a: 51.92
      blind: false
      sGroup: 5
    - lines_out:
      - L45
      sources_out:
      - S3
      min_fault_a: 252.61
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L12
      sources_out: []
      min_fault_a: 252.59
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out: []
      sources_out: []
      min_fault_a: 252.31
      floor_a: 152.86
      blind: false
      sGroup: 5
    - lines_out:
      - L24
      sources_out:
      - S2
      min_fault_a: 252.3
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L45
      sources_out:
      - S2
      min_fault_a: 252.19
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L47
      sources_out: []
      min_fault_a: 252.05
      floor_a: 61.7
      blind: false
      sGroup: 5
    - lines_out: []
      sources_out:
      - S2
      min_fault_a: 251.8
      floor_a: 153.66
      blind: false
      sGroup: 5
    - lines_out:
      - L15
      sources_out: []
      min_fault_a: 251.69
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L24
      sources_out:
      - S3
      min_fault_a: 251.69
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L45
      sources_out: []
      min_fault_a: 251.5
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L23
      sources_out:
      - S3
      min_fault_a: 251.43
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L23
      sources_out: []
      min_fault_a: 251.39
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L78
      sources_out:
      - S2
      min_fault_a: 251.3
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L25
      sources_out:
      - S2
      min_fault_a: 251.18
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L47
      sources_out:
      - S2
      min_fault_a: 251.16
      floor_a: 63.78
      blind: false
      sGroup: 5
    - lines_out:
      - L49
      sources_out:
      - S3
      min_fault_a: 251.12
      floor_a: 74.53
      blind: false
      sGroup: 5
    - lines_out:
      - L23
      sources_out:
      - S2
      min_fault_a: 250.65
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out: []
      sources_out:
      - S3
      min_fault_a: 250.03
      floor_a: 156.87
      blind: false
      sGroup: 5
    - lines_out:
      - L34
      sources_out:
      - S2
      min_fault_a: 250.0
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L25
      sources_out: []
      min_fault_a: 249.94
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L49
      sources_out:
      - S2
      min_fault_a: 249.89
      floor_a: 66.9
      blind: false
      sGroup: 5
    - lines_out:
      - L34
      sources_out:
      - S3
      min_fault_a: 249.81
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L56
      sources_out: []
      min_fault_a: 249.77
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L12
      sources_out:
      - S3
      min_fault_a: 249.59
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L1314
      sources_out:
      - S1
      min_fault_a: 249.42
      floor_a: 153.76
      blind: false
      sGroup: 5
    - lines_out:
      - L25
      sources_out:
      - S8
      min_fault_a: 249.28
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L78
      sources_out:
      - S6
      min_fault_a: 249.11
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L47
      sources_out:
      - S3
      min_fault_a: 248.86
      floor_a: 66.2
      blind: false
      sGroup: 5
    - lines_out:
      - L25
      sources_out:
      - S3
      min_fault_a: 248.82
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L56
      sources_out:
      - S2
      min_fault_a: 248.1
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L12
      sources_out:
      - S2
      min_fault_a: 248.09
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L15
      sources_out:
      - S8
      min_fault_a: 248.08
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L56
      sources_out:
      - S8
      min_fault_a: 247.49
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L910
      sources_out:
      - S1
      min_fault_a: 247.41
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L56
      sources_out:
      - S3
      min_fault_a: 246.72
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L910
      sources_out:
      - S8
      min_fault_a: 245.19
      floor_a: 58.44
      blind: false
      sGroup: 5
    - lines_out:
      - L15
      sources_out:
      - S2
      min_fault_a: 243.97
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L45
      sources_out:
      - S6
      min_fault_a: 243.61
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L15
      sources_out:
      - S3
      min_fault_a: 243.58
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L910
      sources_out:
      - S3
      min_fault_a: 243.42
      floor_a: 63.53
      blind: false
      sGroup: 5
    - lines_out:
      - L910
      sources_out: []
      min_fault_a: 242.3
      floor_a: 57.8
      blind: false
      sGroup: 5
    - lines_out:
      - L78
      sources_out:
      - S1
      min_fault_a: 241.54
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L910
      sources_out:
      - S2
      min_fault_a: 239.78
      floor_a: 57.49
      blind: false
      sGroup: 5
    - lines_out:
      - L24
      sources_out:
      - S6
      min_fault_a: 238.2
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L49
      sources_out:
      - S6
      min_fault_a: 236.8
      floor_a: 75.01
      blind: false
      sGroup: 5
    - lines_out:
      - L34
      sources_out:
      - S6
      min_fault_a: 235.21
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out: []
      sources_out:
      - S6
      min_fault_a: 233.0
      floor_a: 159.0
      blind: false
      sGroup: 5
    - lines_out:
      - L23
      sources_out:
      - S6
      min_fault_a: 230.49
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L25
      sources_out:
      - S6
      min_fault_a: 226.56
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L12
      sources_out:
      - S6
      min_fault_a: 222.39
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L611
      sources_out:
      - S6
      min_fault_a: 208.13
      floor_a: 54.34
      blind: false
      sGroup: 6
    - lines_out:
      - L1011
      sources_out:
      - S6
      min_fault_a: 206.05
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L910
      sources_out:
      - S6
      min_fault_a: 204.68
      floor_a: 62.31
      blind: false
      sGroup: 6
    - lines_out:
      - L15
      sources_out:
      - S6
      min_fault_a: 184.55
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L56
      sources_out:
      - S6
      min_fault_a: 95.12
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L612
      sources_out:
      - S1
      min_fault_a: 77.16
      floor_a: 50.0
      blind: true
      sGroup: 7
    - lines_out:
      - L612
      sources_out: []
      min_fault_a: 75.54
      floor_a: 50.0
      blind: true
      sGroup: 7
    - lines_out:
      - L612
      sources_out:
      - S2
      min_fault_a: 74.83
      floor_a: 50.0
      blind: true
      sGroup: 7
    - lines_out:
      - L612
      sources_out:
      - S8
      min_fault_a: 74.75
      floor_a: 50.0
      blind: true
      sGroup: 7
    - lines_out:
      - L612
      sources_out:
      - S3
      min_fault_a: 74.35
      floor_a: 50.0
      blind: true
      sGroup: 7
    - lines_out:
      - L612
      sources_out:
      - S6
      min_fault_a: 72.68
      floor_a: 50.0
      blind: true
      sGroup: 7
  R126:
    relay: R126
    width_a: 15.0
    groups:
    - sGroup: 1
      lower_a: 174.35
      upper_a: 189.35
      StrVal: 87.18
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 2
      lower_a: 159.35
      upper_a: 174.35
      StrVal: 79.68
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 3
      lower_a: 129.35
      upper_a: 144.35
      StrVal: 128.19
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 4
      lower_a: 114.35
      upper_a: 129.35
      StrVal: 65.03
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 5
      lower_a: 99.35
      upper_a: 114.35
      StrVal: 72.7
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 6
      lower_a: 84.35
      upper_a: 99.35
      StrVal: 72.0
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 7
      lower_a: 69.35
      upper_a: 84.35
      StrVal: 57.87
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 8
      lower_a: 54.35
      upper_a: 69.35
      StrVal: 50.0
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 9
      lower_a: 262.29
      upper_a: 277.29
      StrVal: 262.29
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 10
      lower_a: 318.69
      upper_a: 333.69
      StrVal: 318.69
      TmMult: 0.025
      curve: standard inverse/IEC
    selection:
    - lines_out:
      - L613
      sources_out:
      - S6
      min_fault_a: 240.27
      floor_a: 262.29
      blind: true
      sGroup: 9
    - lines_out:
      - L613
      sources_out: []
      min_fault_a: 189.35
      floor_a: 50.0
      blind: false
      sGroup: 1
    - lines_out:
      - L613
      sources_out:
      - S8
      min_fault_a: 189.13
      floor_a: 50.0
      blind: false
      sGroup: 1
    - lines_out:
      - L613
      sources_out:
      - S1
      min_fault_a: 186.81
      floor_a: 50.0
      blind: false
      sGroup: 1
    - lines_out:
      - L613
      sources_out:
      - S2
      min_fault_a: 177.52
      floor_a: 50.0
      blind: false
      sGroup: 1
    - lines_out:
      - L611
      sources_out:
      - S6
      min_fault_a: 175.92
      floor_a: 318.69
      blind: true
      sGroup: 10
    - lines_out:
      - L1011
      sources_out:
      - S6
      min_fault_a: 173.65
      floor_a: 50.0
      blind: false
      sGroup: 2
    - lines_out:
      - L910
      sources_out:
      - S6
      min_fault_a: 170.42
      floor_a: 50.0
      blind: false
      sGroup: 2
    - lines_out:
      - L613
      sources_out:
      - S3
      min_fault_a: 168.98
      floor_a: 50.0
      blind: false
      sGroup: 2
    - lines_out:
      - L611
      sources_out: []
      min_fault_a: 142.85
      floor_a: 65.82
      blind: false
      sGroup: 3
    - lines_out:
      - L56
      sources_out:
      - S6
      min_fault_a: 141.85
      floor_a: 128.19
      blind: false
      sGroup: 3
    - lines_out:
      - L1011
      sources_out: []
      min_fault_a: 139.8
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out:
      - L910
      sources_out: []
      min_fault_a: 135.11
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out:
      - L910
      sources_out:
      - S8
      min_fault_a: 129.55
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out:
      - L910
      sources_out:
      - S1
      min_fault_a: 126.17
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L611
      sources_out:
      - S2
      min_fault_a: 125.59
      floor_a: 63.87
      blind: false
      sGroup: 4
    - lines_out:
      - L1011
      sources_out:
      - S8
      min_fault_a: 123.92
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L910
      sources_out:
      - S2
      min_fault_a: 123.5
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L1011
      sources_out:
      - S2
      min_fault_a: 120.93
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L1011
      sources_out:
      - S1
      min_fault_a: 120.82
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L611
      sources_out:
      - S8
      min_fault_a: 117.26
      floor_a: 65.03
      blind: false
      sGroup: 4
    - lines_out:
      - L611
      sources_out:
      - S1
      min_fault_a: 114.98
      floor_a: 63.69
      blind: false
      sGroup: 4
    - lines_out:
      - L910
      sources_out:
      - S3
      min_fault_a: 114.93
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L1011
      sources_out:
      - S3
      min_fault_a: 110.79
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L25
      sources_out:
      - S6
      min_fault_a: 109.33
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L56
      sources_out:
      - S8
      min_fault_a: 109.25
      floor_a: 69.46
      blind: false
      sGroup: 5
    - lines_out:
      - L45
      sources_out:
      - S6
      min_fault_a: 109.02
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L611
      sources_out:
      - S3
      min_fault_a: 107.68
      floor_a: 72.7
      blind: false
      sGroup: 5
    - lines_out:
      - L78
      sources_out:
      - S6
      min_fault_a: 107.38
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L23
      sources_out:
      - S6
      min_fault_a: 107.29
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L15
      sources_out:
      - S6
      min_fault_a: 107.06
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L47
      sources_out:
      - S6
      min_fault_a: 106.89
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out: []
      sources_out:
      - S6
      min_fault_a: 106.61
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L12
      sources_out:
      - S6
      min_fault_a: 104.1
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L24
      sources_out:
      - S6
      min_fault_a: 100.95
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L34
      sources_out:
      - S6
      min_fault_a: 100.7
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L79
      sources_out:
      - S6
      min_fault_a: 96.29
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L56
      sources_out:
      - S1
      min_fault_a: 95.94
      floor_a: 61.9
      blind: false
      sGroup: 6
    - lines_out:
      - L56
      sources_out: []
      min_fault_a: 95.74
      floor_a: 72.0
      blind: false
      sGroup: 6
    - lines_out:
      - L49
      sources_out:
      - S6
      min_fault_a: 93.79
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L25
      sources_out:
      - S8
      min_fault_a: 91.35
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L56
      sources_out:
      - S2
      min_fault_a: 90.8
      floor_a: 69.53
      blind: false
      sGroup: 6
    - lines_out:
      - L47
      sources_out: []
      min_fault_a: 90.21
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L45
      sources_out:
      - S1
      min_fault_a: 90.14
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L45
      sources_out: []
      min_fault_a: 89.24
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L47
      sources_out:
      - S1
      min_fault_a: 88.18
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L23
      sources_out:
      - S8
      min_fault_a: 86.9
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L23
      sources_out:
      - S1
      min_fault_a: 86.57
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L25
      sources_out:
      - S1
      min_fault_a: 86.51
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L47
      sources_out:
      - S2
      min_fault_a: 86.45
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L56
      sources_out:
      - S3
      min_fault_a: 86.17
      floor_a: 67.49
      blind: false
      sGroup: 6
    - lines_out:
      - L12
      sources_out: []
      min_fault_a: 86.06
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L25
      sources_out: []
      min_fault_a: 86.03
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L23
      sources_out: []
      min_fault_a: 86.01
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L78
      sources_out: []
      min_fault_a: 85.88
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L78
      sources_out:
      - S8
      min_fault_a: 85.88
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out: []
      sources_out:
      - S8
      min_fault_a: 85.88
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L12
      sources_out:
      - S1
      min_fault_a: 85.69
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L15
      sources_out:
      - S1
      min_fault_a: 85.69
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out: []
      sources_out:
      - S1
      min_fault_a: 85.52
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L45
      sources_out:
      - S8
      min_fault_a: 84.92
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out: []
      sources_out: []
      min_fault_a: 84.54
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L45
      sources_out:
      - S2
      min_fault_a: 83.77
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L15
      sources_out: []
      min_fault_a: 83.01
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L24
      sources_out:
      - S1
      min_fault_a: 82.56
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L23
      sources_out:
      - S2
      min_fault_a: 82.13
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L47
      sources_out:
      - S3
      min_fault_a: 82.03
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L24
      sources_out: []
      min_fault_a: 81.3
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L25
      sources_out:
      - S2
      min_fault_a: 81.15
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out: []
      sources_out:
      - S2
      min_fault_a: 80.53
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L34
      sources_out:
      - S1
      min_fault_a: 80.09
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L12
      sources_out:
      - S8
      min_fault_a: 79.48
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L34
      sources_out: []
      min_fault_a: 79.48
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L15
      sources_out:
      - S2
      min_fault_a: 79.3
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L24
      sources_out:
      - S2
      min_fault_a: 79.15
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L79
      sources_out: []
      min_fault_a: 78.95
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L78
      sources_out:
      - S2
      min_fault_a: 78.86
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L1314
      sources_out:
      - S1
      min_fault_a: 78.52
      floor_a: 57.87
      blind: false
      sGroup: 7
    - lines_out:
      - L12
      sources_out:
      - S2
      min_fault_a: 77.96
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L45
      sources_out:
      - S3
      min_fault_a: 77.8
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L1213
      sources_out:
      - S1
      min_fault_a: 77.67
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L25
      sources_out:
      - S3
      min_fault_a: 77.66
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L47
      sources_out:
      - S8
      min_fault_a: 77.53
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out: []
      sources_out:
      - S3
      min_fault_a: 77.0
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L1314
      sources_out: []
      min_fault_a: 76.91
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L1314
      sources_out:
      - S2
      min_fault_a: 76.24
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L1314
      sources_out:
      - S8
      min_fault_a: 76.23
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L15
      sources_out:
      - S3
      min_fault_a: 76.19
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L34
      sources_out:
      - S3
      min_fault_a: 76.17
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L1213
      sources_out: []
      min_fault_a: 76.07
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L1314
      sources_out:
      - S3
      min_fault_a: 75.82
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L49
      sources_out:
      - S1
      min_fault_a: 75.75
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L34
      sources_out:
      - S2
      min_fault_a: 75.73
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L1213
      sources_out:
      - S2
      min_fault_a: 75.38
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L1213
      sources_out:
      - S8
      min_fault_a: 75.33
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L1213
      sources_out:
      - S3
      min_fault_a: 74.93
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L79
      sources_out:
      - S2
      min_fault_a: 74.92
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L23
      sources_out:
      - S3
      min_fault_a: 74.72
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L49
      sources_out: []
      min_fault_a: 74.41
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L15
      sources_out:
      - S8
      min_fault_a: 74.32
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L12
      sources_out:
      - S3
      min_fault_a: 74.08
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L24
      sources_out:
      - S3
      min_fault_a: 73.07
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L1213
      sources_out:
      - S6
      min_fault_a: 72.96
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L1314
      sources_out:
      - S6
      min_fault_a: 72.86
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L24
      sources_out:
      - S8
      min_fault_a: 72.14
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L49
      sources_out:
      - S2
      min_fault_a: 71.12
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L49
      sources_out:
      - S8
      min_fault_a: 71.11
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L79
      sources_out:
      - S8
      min_fault_a: 69.92
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L34
      sources_out:
      - S8
      min_fault_a: 69.59
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L78
      sources_out:
      - S1
      min_fault_a: 69.08
      floor_a: 50.0
      blind: false
      sGroup: 8
    - lines_out:
      - L49
      sources_out:
      - S3
      min_fault_a: 68.48
      floor_a: 50.0
      blind: false
      sGroup: 8
    - lines_out:
      - L79
      sources_out:
      - S3
      min_fault_a: 68.28
      floor_a: 50.0
      blind: false
      sGroup: 8
    - lines_out:
      - L79
      sources_out:
      - S1
      min_fault_a: 68.13
      floor_a: 50.0
      blind: false
      sGroup: 8
    - lines_out:
      - L78
      sources_out:
      - S3
      min_fault_a: 67.27
      floor_a: 50.0
      blind: false
      sGroup: 8
    - lines_out:
      - L914
      sources_out:
      - S1
      min_fault_a: 54.92
      floor_a: 50.0
      blind: false
      sGroup: 8
    - lines_out:
      - L914
      sources_out: []
      min_fault_a: 53.77
      floor_a: 50.0
      blind: true
      sGroup: 8
    - lines_out:
      - L914
      sources_out:
      - S2
      min_fault_a: 53.31
      floor_a: 50.0
      blind: true
      sGroup: 8
    - lines_out:
      - L914
      sources_out:
      - S8
      min_fault_a: 53.3
      floor_a: 50.0
      blind: true
      sGroup: 8
    - lines_out:
      - L914
      sources_out:
      - S3
      min_fault_a: 53.01
      floor_a: 50.0
      blind: true
      sGroup: 8
    - lines_out:
      - L914
      sources_out:
      - S6
      min_fault_a: 50.84
      floor_a: 50.0
      blind: true
      sGroup: 8
  R1312:
    relay: R1312
    width_a: 90.0
    groups:
    - sGroup: 1
      lower_a: 847.7
      upper_a: 937.7
      StrVal: 423.85
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 2
      lower_a: 667.7
      upper_a: 757.7
      StrVal: 372.54
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 3
      lower_a: 577.7
      upper_a: 667.7
      StrVal: 288.85
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 4
      lower_a: 487.7
      upper_a: 577.7
      StrVal: 243.85
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 5
      lower_a: 397.7
      upper_a: 487.7
      StrVal: 198.85
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 6
      lower_a: 307.7
      upper_a: 397.7
      StrVal: 153.85
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 7
      lower_a: 217.7
      upper_a: 307.7
      StrVal: 108.85
      TmMult: 0.025
      curve: standard inverse/IEC
    selection:
    - lines_out:
      - L612
      sources_out:
      - S6
      min_fault_a: 937.7
      floor_a: 410.62
      blind: false
      sGroup: 1
    - lines_out:
      - L612
      sources_out: []
      min_fault_a: 748.76
      floor_a: 337.46
      blind: false
      sGroup: 2
    - lines_out:
      - L612
      sources_out:
      - S1
      min_fault_a: 736.63
      floor_a: 209.02
      blind: false
      sGroup: 2
    - lines_out:
      - L612
      sources_out:
      - S2
      min_fault_a: 727.27
      floor_a: 341.06
      blind: false
      sGroup: 2
    - lines_out:
      - L612
      sources_out:
      - S8
      min_fault_a: 723.87
      floor_a: 343.26
      blind: false
      sGroup: 2
    - lines_out:
      - L612
      sources_out:
      - S3
      min_fault_a: 715.66
      floor_a: 372.54
      blind: false
      sGroup: 2
    - lines_out:
      - L910
      sources_out:
      - S6
      min_fault_a: 592.63
      floor_a: 70.95
      blind: false
      sGroup: 3
    - lines_out:
      - L1011
      sources_out:
      - S6
      min_fault_a: 574.2
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L611
      sources_out:
      - S6
      min_fault_a: 553.33
      floor_a: 85.16
      blind: false
      sGroup: 4
    - lines_out:
      - L78
      sources_out:
      - S6
      min_fault_a: 503.96
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L56
      sources_out:
      - S6
      min_fault_a: 487.86
      floor_a: 83.1
      blind: false
      sGroup: 4
    - lines_out:
      - L79
      sources_out:
      - S6
      min_fault_a: 487.32
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L45
      sources_out:
      - S6
      min_fault_a: 486.67
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L47
      sources_out:
      - S6
      min_fault_a: 482.65
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L23
      sources_out:
      - S6
      min_fault_a: 478.3
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out: []
      sources_out:
      - S6
      min_fault_a: 475.69
      floor_a: 84.98
      blind: false
      sGroup: 5
    - lines_out:
      - L25
      sources_out:
      - S6
      min_fault_a: 469.3
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L12
      sources_out:
      - S6
      min_fault_a: 454.88
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L1011
      sources_out: []
      min_fault_a: 453.04
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L24
      sources_out:
      - S6
      min_fault_a: 451.57
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L910
      sources_out: []
      min_fault_a: 447.3
      floor_a: 54.38
      blind: false
      sGroup: 5
    - lines_out:
      - L34
      sources_out:
      - S6
      min_fault_a: 441.84
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L611
      sources_out: []
      min_fault_a: 441.8
      floor_a: 74.46
      blind: false
      sGroup: 5
    - lines_out:
      - L49
      sources_out:
      - S6
      min_fault_a: 440.32
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L910
      sources_out:
      - S8
      min_fault_a: 434.01
      floor_a: 55.51
      blind: false
      sGroup: 5
    - lines_out:
      - L910
      sources_out:
      - S1
      min_fault_a: 424.95
      floor_a: 56.97
      blind: false
      sGroup: 5
    - lines_out:
      - L47
      sources_out: []
      min_fault_a: 424.18
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L1011
      sources_out:
      - S1
      min_fault_a: 423.98
      floor_a: 50.09
      blind: false
      sGroup: 5
    - lines_out:
      - L1011
      sources_out:
      - S8
      min_fault_a: 420.78
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L15
      sources_out:
      - S6
      min_fault_a: 419.72
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L910
      sources_out:
      - S2
      min_fault_a: 418.56
      floor_a: 56.37
      blind: false
      sGroup: 5
    - lines_out:
      - L1011
      sources_out:
      - S2
      min_fault_a: 418.54
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L611
      sources_out:
      - S2
      min_fault_a: 414.47
      floor_a: 74.36
      blind: false
      sGroup: 5
    - lines_out:
      - L611
      sources_out:
      - S1
      min_fault_a: 414.42
      floor_a: 55.55
      blind: false
      sGroup: 5
    - lines_out:
      - L45
      sources_out: []
      min_fault_a: 413.29
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L47
      sources_out:
      - S2
      min_fault_a: 410.54
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L45
      sources_out:
      - S8
      min_fault_a: 405.35
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L910
      sources_out:
      - S3
      min_fault_a: 404.48
      floor_a: 52.4
      blind: false
      sGroup: 5
    - lines_out:
      - L611
      sources_out:
      - S8
      min_fault_a: 401.7
      floor_a: 76.29
      blind: false
      sGroup: 5
    - lines_out:
      - L78
      sources_out: []
      min_fault_a: 400.18
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L78
      sources_out:
      - S8
      min_fault_a: 400.18
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out: []
      sources_out:
      - S8
      min_fault_a: 400.18
      floor_a: 77.42
      blind: false
      sGroup: 5
    - lines_out:
      - L1011
      sources_out:
      - S3
      min_fault_a: 400.1
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L23
      sources_out:
      - S8
      min_fault_a: 399.42
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L23
      sources_out: []
      min_fault_a: 398.54
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out: []
      sources_out: []
      min_fault_a: 398.5
      floor_a: 79.79
      blind: false
      sGroup: 5
    - lines_out:
      - L47
      sources_out:
      - S3
      min_fault_a: 398.21
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L47
      sources_out:
      - S8
      min_fault_a: 397.01
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L611
      sources_out:
      - S3
      min_fault_a: 394.35
      floor_a: 85.43
      blind: false
      sGroup: 6
    - lines_out:
      - L12
      sources_out: []
      min_fault_a: 393.47
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L45
      sources_out:
      - S2
      min_fault_a: 391.78
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L79
      sources_out: []
      min_fault_a: 388.73
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L25
      sources_out:
      - S8
      min_fault_a: 387.86
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L56
      sources_out:
      - S1
      min_fault_a: 387.01
      floor_a: 55.25
      blind: false
      sGroup: 6
    - lines_out:
      - L24
      sources_out: []
      min_fault_a: 386.97
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L45
      sources_out:
      - S1
      min_fault_a: 386.45
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L12
      sources_out:
      - S8
      min_fault_a: 385.86
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L25
      sources_out: []
      min_fault_a: 384.93
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L613
      sources_out:
      - S6
      min_fault_a: 382.75
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L23
      sources_out:
      - S2
      min_fault_a: 382.69
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L47
      sources_out:
      - S1
      min_fault_a: 382.04
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out: []
      sources_out:
      - S2
      min_fault_a: 380.71
      floor_a: 77.48
      blind: false
      sGroup: 6
    - lines_out:
      - L23
      sources_out:
      - S1
      min_fault_a: 380.39
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L12
      sources_out:
      - S1
      min_fault_a: 379.79
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L15
      sources_out:
      - S1
      min_fault_a: 379.78
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out: []
      sources_out:
      - S1
      min_fault_a: 379.65
      floor_a: 68.27
      blind: false
      sGroup: 6
    - lines_out:
      - L25
      sources_out:
      - S1
      min_fault_a: 379.31
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L56
      sources_out:
      - S8
      min_fault_a: 379.3
      floor_a: 77.39
      blind: false
      sGroup: 6
    - lines_out:
      - L78
      sources_out:
      - S2
      min_fault_a: 378.22
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L45
      sources_out:
      - S3
      min_fault_a: 377.51
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L56
      sources_out: []
      min_fault_a: 376.64
      floor_a: 80.08
      blind: false
      sGroup: 6
    - lines_out:
      - L34
      sources_out: []
      min_fault_a: 375.56
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L79
      sources_out:
      - S2
      min_fault_a: 374.87
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L24
      sources_out:
      - S1
      min_fault_a: 374.57
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L24
      sources_out:
      - S2
      min_fault_a: 373.71
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L24
      sources_out:
      - S8
      min_fault_a: 371.79
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L79
      sources_out:
      - S8
      min_fault_a: 370.26
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L25
      sources_out:
      - S2
      min_fault_a: 370.12
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L34
      sources_out:
      - S1
      min_fault_a: 369.98
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L56
      sources_out:
      - S2
      min_fault_a: 369.83
      floor_a: 77.52
      blind: false
      sGroup: 6
    - lines_out: []
      sources_out:
      - S3
      min_fault_a: 367.42
      floor_a: 84.02
      blind: false
      sGroup: 6
    - lines_out:
      - L15
      sources_out: []
      min_fault_a: 366.35
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L23
      sources_out:
      - S3
      min_fault_a: 365.68
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L49
      sources_out: []
      min_fault_a: 364.99
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L12
      sources_out:
      - S2
      min_fault_a: 364.49
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L56
      sources_out:
      - S3
      min_fault_a: 364.36
      floor_a: 81.23
      blind: false
      sGroup: 6
    - lines_out:
      - L49
      sources_out:
      - S1
      min_fault_a: 363.87
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L79
      sources_out:
      - S3
      min_fault_a: 363.48
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L49
      sources_out:
      - S8
      min_fault_a: 363.2
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L34
      sources_out:
      - S3
      min_fault_a: 361.62
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L34
      sources_out:
      - S2
      min_fault_a: 360.93
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L24
      sources_out:
      - S3
      min_fault_a: 360.42
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L25
      sources_out:
      - S3
      min_fault_a: 360.09
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L34
      sources_out:
      - S8
      min_fault_a: 359.79
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L15
      sources_out:
      - S2
      min_fault_a: 355.58
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L78
      sources_out:
      - S3
      min_fault_a: 355.53
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L914
      sources_out:
      - S6
      min_fault_a: 353.94
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L49
      sources_out:
      - S2
      min_fault_a: 350.8
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L12
      sources_out:
      - S3
      min_fault_a: 350.73
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L15
      sources_out:
      - S3
      min_fault_a: 348.99
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L79
      sources_out:
      - S1
      min_fault_a: 348.02
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L15
      sources_out:
      - S8
      min_fault_a: 347.7
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L1314
      sources_out:
      - S6
      min_fault_a: 343.74
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L49
      sources_out:
      - S3
      min_fault_a: 343.45
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L613
      sources_out:
      - S1
      min_fault_a: 342.2
      floor_a: 128.18
      blind: false
      sGroup: 6
    - lines_out:
      - L613
      sources_out: []
      min_fault_a: 339.19
      floor_a: 128.57
      blind: false
      sGroup: 6
    - lines_out:
      - L78
      sources_out:
      - S1
      min_fault_a: 332.94
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L613
      sources_out:
      - S8
      min_fault_a: 331.76
      floor_a: 126.58
      blind: false
      sGroup: 6
    - lines_out:
      - L613
      sources_out:
      - S2
      min_fault_a: 324.42
      floor_a: 125.85
      blind: false
      sGroup: 6
    - lines_out:
      - L613
      sources_out:
      - S3
      min_fault_a: 314.69
      floor_a: 124.91
      blind: false
      sGroup: 6
    - lines_out:
      - L914
      sources_out: []
      min_fault_a: 286.52
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L1314
      sources_out: []
      min_fault_a: 281.9
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L914
      sources_out:
      - S2
      min_fault_a: 276.23
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L1314
      sources_out:
      - S2
      min_fault_a: 273.02
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L914
      sources_out:
      - S3
      min_fault_a: 271.22
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L1314
      sources_out:
      - S3
      min_fault_a: 269.28
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L914
      sources_out:
      - S8
      min_fault_a: 268.16
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L914
      sources_out:
      - S1
      min_fault_a: 266.86
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L1314
      sources_out:
      - S8
      min_fault_a: 265.37
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L1314
      sources_out:
      - S1
      min_fault_a: 249.42
      floor_a: 85.78
      blind: false
      sGroup: 7
  R1314:
    relay: R1314
    width_a: 80.0
    groups:
    - sGroup: 1
      lower_a: 721.72
      upper_a: 801.72
      StrVal: 471.24
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 2
      lower_a: 561.72
      upper_a: 641.72
      StrVal: 468.1
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 3
      lower_a: 481.72
      upper_a: 561.72
      StrVal: 291.34
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 4
      lower_a: 401.72
      upper_a: 481.72
      StrVal: 266.54
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 5
      lower_a: 321.72
      upper_a: 401.72
      StrVal: 160.86
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 6
      lower_a: 241.72
      upper_a: 321.72
      StrVal: 120.86
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 7
      lower_a: 81.72
      upper_a: 161.72
      StrVal: 50.0
      TmMult: 0.025
      curve: standard inverse/IEC
    selection:
    - lines_out:
      - L914
      sources_out:
      - S6
      min_fault_a: 801.72
      floor_a: 471.24
      blind: false
      sGroup: 1
    - lines_out:
      - L914
      sources_out: []
      min_fault_a: 630.1
      floor_a: 423.53
      blind: false
      sGroup: 2
    - lines_out:
      - L914
      sources_out:
      - S2
      min_fault_a: 616.03
      floor_a: 435.68
      blind: false
      sGroup: 2
    - lines_out:
      - L914
      sources_out:
      - S8
      min_fault_a: 612.93
      floor_a: 438.09
      blind: false
      sGroup: 2
    - lines_out:
      - L914
      sources_out:
      - S1
      min_fault_a: 612.24
      floor_a: 328.81
      blind: false
      sGroup: 2
    - lines_out:
      - L914
      sources_out:
      - S3
      min_fault_a: 612.11
      floor_a: 468.1
      blind: false
      sGroup: 2
    - lines_out:
      - L611
      sources_out:
      - S8
      min_fault_a: 593.44
      floor_a: 302.04
      blind: false
      sGroup: 2
    - lines_out:
      - L611
      sources_out:
      - S3
      min_fault_a: 588.97
      floor_a: 298.67
      blind: false
      sGroup: 2
    - lines_out:
      - L611
      sources_out:
      - S1
      min_fault_a: 587.99
      floor_a: 250.43
      blind: false
      sGroup: 2
    - lines_out:
      - L611
      sources_out:
      - S2
      min_fault_a: 577.24
      floor_a: 268.35
      blind: false
      sGroup: 2
    - lines_out:
      - L611
      sources_out: []
      min_fault_a: 573.25
      floor_a: 250.31
      blind: false
      sGroup: 2
    - lines_out:
      - L1011
      sources_out:
      - S8
      min_fault_a: 559.62
      floor_a: 193.03
      blind: false
      sGroup: 3
    - lines_out:
      - L1011
      sources_out:
      - S3
      min_fault_a: 555.3
      floor_a: 190.31
      blind: false
      sGroup: 3
    - lines_out:
      - L1011
      sources_out:
      - S1
      min_fault_a: 553.26
      floor_a: 137.97
      blind: false
      sGroup: 3
    - lines_out:
      - L1011
      sources_out:
      - S2
      min_fault_a: 543.4
      floor_a: 159.31
      blind: false
      sGroup: 3
    - lines_out:
      - L1011
      sources_out: []
      min_fault_a: 542.86
      floor_a: 140.22
      blind: false
      sGroup: 3
    - lines_out:
      - L79
      sources_out:
      - S6
      min_fault_a: 512.96
      floor_a: 266.89
      blind: false
      sGroup: 3
    - lines_out:
      - L79
      sources_out:
      - S1
      min_fault_a: 512.3
      floor_a: 200.22
      blind: false
      sGroup: 3
    - lines_out:
      - L910
      sources_out:
      - S8
      min_fault_a: 510.96
      floor_a: 174.4
      blind: false
      sGroup: 3
    - lines_out:
      - L47
      sources_out:
      - S8
      min_fault_a: 509.25
      floor_a: 192.7
      blind: false
      sGroup: 3
    - lines_out:
      - L49
      sources_out:
      - S1
      min_fault_a: 507.39
      floor_a: 188.42
      blind: false
      sGroup: 3
    - lines_out:
      - L34
      sources_out:
      - S1
      min_fault_a: 507.36
      floor_a: 114.95
      blind: false
      sGroup: 3
    - lines_out:
      - L45
      sources_out:
      - S8
      min_fault_a: 507.3
      floor_a: 131.17
      blind: false
      sGroup: 3
    - lines_out:
      - L78
      sources_out:
      - S3
      min_fault_a: 507.1
      floor_a: 155.94
      blind: false
      sGroup: 3
    - lines_out:
      - L24
      sources_out:
      - S1
      min_fault_a: 506.65
      floor_a: 99.13
      blind: false
      sGroup: 3
    - lines_out:
      - L79
      sources_out:
      - S3
      min_fault_a: 506.43
      floor_a: 261.54
      blind: false
      sGroup: 3
    - lines_out:
      - L34
      sources_out:
      - S8
      min_fault_a: 506.41
      floor_a: 142.49
      blind: false
      sGroup: 3
    - lines_out:
      - L79
      sources_out:
      - S8
      min_fault_a: 505.93
      floor_a: 252.25
      blind: false
      sGroup: 3
    - lines_out:
      - L24
      sources_out:
      - S8
      min_fault_a: 505.84
      floor_a: 140.61
      blind: false
      sGroup: 3
    - lines_out:
      - L49
      sources_out:
      - S8
      min_fault_a: 505.66
      floor_a: 205.47
      blind: false
      sGroup: 3
    - lines_out:
      - L45
      sources_out:
      - S3
      min_fault_a: 504.29
      floor_a: 138.6
      blind: false
      sGroup: 3
    - lines_out:
      - L910
      sources_out:
      - S1
      min_fault_a: 503.73
      floor_a: 144.05
      blind: false
      sGroup: 3
    - lines_out:
      - L910
      sources_out:
      - S3
      min_fault_a: 503.14
      floor_a: 188.93
      blind: false
      sGroup: 3
    - lines_out: []
      sources_out:
      - S1
      min_fault_a: 501.67
      floor_a: 282.55
      blind: false
      sGroup: 3
    - lines_out:
      - L47
      sources_out:
      - S1
      min_fault_a: 501.58
      floor_a: 163.51
      blind: false
      sGroup: 3
    - lines_out:
      - L79
      sources_out:
      - S2
      min_fault_a: 501.49
      floor_a: 249.03
      blind: false
      sGroup: 3
    - lines_out:
      - L24
      sources_out:
      - S3
      min_fault_a: 501.4
      floor_a: 136.6
      blind: false
      sGroup: 3
    - lines_out:
      - L79
      sources_out: []
      min_fault_a: 501.39
      floor_a: 240.67
      blind: false
      sGroup: 3
    - lines_out:
      - L45
      sources_out:
      - S1
      min_fault_a: 501.18
      floor_a: 85.19
      blind: false
      sGroup: 3
    - lines_out:
      - L23
      sources_out:
      - S3
      min_fault_a: 500.52
      floor_a: 134.08
      blind: false
      sGroup: 3
    - lines_out:
      - L78
      sources_out:
      - S2
      min_fault_a: 500.46
      floor_a: 135.69
      blind: false
      sGroup: 3
    - lines_out:
      - L12
      sources_out:
      - S8
      min_fault_a: 499.26
      floor_a: 123.52
      blind: false
      sGroup: 3
    - lines_out:
      - L12
      sources_out:
      - S1
      min_fault_a: 499.22
      floor_a: 83.63
      blind: false
      sGroup: 3
    - lines_out:
      - L15
      sources_out:
      - S1
      min_fault_a: 499.22
      floor_a: 83.63
      blind: false
      sGroup: 3
    - lines_out:
      - L78
      sources_out: []
      min_fault_a: 499.22
      floor_a: 123.07
      blind: false
      sGroup: 3
    - lines_out:
      - L78
      sources_out:
      - S8
      min_fault_a: 499.22
      floor_a: 123.07
      blind: false
      sGroup: 3
    - lines_out: []
      sources_out:
      - S8
      min_fault_a: 499.22
      floor_a: 291.34
      blind: false
      sGroup: 3
    - lines_out:
      - L49
      sources_out:
      - S3
      min_fault_a: 498.71
      floor_a: 221.52
      blind: false
      sGroup: 3
    - lines_out:
      - L23
      sources_out:
      - S1
      min_fault_a: 497.72
      floor_a: 86.26
      blind: false
      sGroup: 3
    - lines_out:
      - L34
      sources_out: []
      min_fault_a: 497.65
      floor_a: 108.32
      blind: false
      sGroup: 3
    - lines_out:
      - L23
      sources_out:
      - S8
      min_fault_a: 496.92
      floor_a: 117.15
      blind: false
      sGroup: 3
    - lines_out:
      - L12
      sources_out:
      - S3
      min_fault_a: 496.9
      floor_a: 133.59
      blind: false
      sGroup: 3
    - lines_out: []
      sources_out:
      - S3
      min_fault_a: 495.66
      floor_a: 290.21
      blind: false
      sGroup: 3
    - lines_out:
      - L56
      sources_out:
      - S1
      min_fault_a: 495.43
      floor_a: 93.99
      blind: false
      sGroup: 3
    - lines_out:
      - L24
      sources_out: []
      min_fault_a: 495.38
      floor_a: 110.76
      blind: false
      sGroup: 3
    - lines_out:
      - L25
      sources_out:
      - S1
      min_fault_a: 494.9
      floor_a: 75.85
      blind: false
      sGroup: 3
    - lines_out:
      - L34
      sources_out:
      - S3
      min_fault_a: 494.82
      floor_a: 119.39
      blind: false
      sGroup: 3
    - lines_out:
      - L910
      sources_out:
      - S2
      min_fault_a: 494.69
      floor_a: 172.18
      blind: false
      sGroup: 3
    - lines_out:
      - L34
      sources_out:
      - S2
      min_fault_a: 494.56
      floor_a: 116.23
      blind: false
      sGroup: 3
    - lines_out:
      - L49
      sources_out:
      - S2
      min_fault_a: 493.41
      floor_a: 199.79
      blind: false
      sGroup: 3
    - lines_out:
      - L49
      sources_out: []
      min_fault_a: 493.01
      floor_a: 198.03
      blind: false
      sGroup: 3
    - lines_out:
      - L25
      sources_out:
      - S8
      min_fault_a: 492.19
      floor_a: 110.37
      blind: false
      sGroup: 3
    - lines_out:
      - L25
      sources_out:
      - S3
      min_fault_a: 492.16
      floor_a: 115.16
      blind: false
      sGroup: 3
    - lines_out:
      - L47
      sources_out:
      - S3
      min_fault_a: 491.84
      floor_a: 197.27
      blind: false
      sGroup: 3
    - lines_out: []
      sources_out: []
      min_fault_a: 491.67
      floor_a: 276.41
      blind: false
      sGroup: 3
    - lines_out:
      - L56
      sources_out: []
      min_fault_a: 491.41
      floor_a: 105.36
      blind: false
      sGroup: 3
    - lines_out:
      - L45
      sources_out:
      - S2
      min_fault_a: 491.11
      floor_a: 104.26
      blind: false
      sGroup: 3
    - lines_out:
      - L12
      sources_out: []
      min_fault_a: 490.99
      floor_a: 82.66
      blind: false
      sGroup: 3
    - lines_out:
      - L24
      sources_out:
      - S2
      min_fault_a: 490.93
      floor_a: 117.2
      blind: false
      sGroup: 3
    - lines_out:
      - L47
      sources_out: []
      min_fault_a: 490.79
      floor_a: 185.41
      blind: false
      sGroup: 3
    - lines_out:
      - L15
      sources_out:
      - S8
      min_fault_a: 490.72
      floor_a: 115.31
      blind: false
      sGroup: 3
    - lines_out:
      - L47
      sources_out:
      - S6
      min_fault_a: 490.58
      floor_a: 196.58
      blind: false
      sGroup: 3
    - lines_out:
      - L910
      sources_out: []
      min_fault_a: 490.26
      floor_a: 172.48
      blind: false
      sGroup: 3
    - lines_out:
      - L15
      sources_out: []
      min_fault_a: 490.08
      floor_a: 88.11
      blind: false
      sGroup: 3
    - lines_out:
      - L12
      sources_out:
      - S2
      min_fault_a: 490.05
      floor_a: 110.78
      blind: false
      sGroup: 3
    - lines_out:
      - L45
      sources_out: []
      min_fault_a: 490.04
      floor_a: 84.11
      blind: false
      sGroup: 3
    - lines_out:
      - L56
      sources_out:
      - S2
      min_fault_a: 489.26
      floor_a: 111.38
      blind: false
      sGroup: 3
    - lines_out: []
      sources_out:
      - S2
      min_fault_a: 489.16
      floor_a: 278.59
      blind: false
      sGroup: 3
    - lines_out:
      - L23
      sources_out: []
      min_fault_a: 488.51
      floor_a: 81.3
      blind: false
      sGroup: 3
    - lines_out:
      - L25
      sources_out:
      - S2
      min_fault_a: 487.38
      floor_a: 98.44
      blind: false
      sGroup: 3
    - lines_out:
      - L47
      sources_out:
      - S2
      min_fault_a: 487.04
      floor_a: 190.2
      blind: false
      sGroup: 3
    - lines_out:
      - L23
      sources_out:
      - S2
      min_fault_a: 485.19
      floor_a: 91.42
      blind: false
      sGroup: 3
    - lines_out:
      - L56
      sources_out:
      - S8
      min_fault_a: 484.94
      floor_a: 113.58
      blind: false
      sGroup: 3
    - lines_out:
      - L25
      sources_out: []
      min_fault_a: 484.93
      floor_a: 77.28
      blind: false
      sGroup: 3
    - lines_out:
      - L56
      sources_out:
      - S3
      min_fault_a: 484.0
      floor_a: 116.4
      blind: false
      sGroup: 3
    - lines_out:
      - L15
      sources_out:
      - S3
      min_fault_a: 480.82
      floor_a: 107.73
      blind: false
      sGroup: 4
    - lines_out:
      - L15
      sources_out:
      - S2
      min_fault_a: 478.77
      floor_a: 91.94
      blind: false
      sGroup: 4
    - lines_out:
      - L78
      sources_out:
      - S1
      min_fault_a: 476.81
      floor_a: 127.42
      blind: false
      sGroup: 4
    - lines_out:
      - L612
      sources_out:
      - S8
      min_fault_a: 466.44
      floor_a: 85.33
      blind: false
      sGroup: 4
    - lines_out:
      - L612
      sources_out:
      - S1
      min_fault_a: 465.34
      floor_a: 52.65
      blind: false
      sGroup: 4
    - lines_out:
      - L78
      sources_out:
      - S6
      min_fault_a: 460.81
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L612
      sources_out:
      - S3
      min_fault_a: 459.7
      floor_a: 83.89
      blind: false
      sGroup: 4
    - lines_out:
      - L45
      sources_out:
      - S6
      min_fault_a: 457.21
      floor_a: 100.12
      blind: false
      sGroup: 4
    - lines_out:
      - L612
      sources_out:
      - S2
      min_fault_a: 457.06
      floor_a: 65.28
      blind: false
      sGroup: 4
    - lines_out:
      - L612
      sources_out: []
      min_fault_a: 456.08
      floor_a: 53.66
      blind: false
      sGroup: 4
    - lines_out:
      - L49
      sources_out:
      - S6
      min_fault_a: 451.05
      floor_a: 224.68
      blind: false
      sGroup: 4
    - lines_out:
      - L24
      sources_out:
      - S6
      min_fault_a: 448.45
      floor_a: 103.37
      blind: false
      sGroup: 4
    - lines_out:
      - L611
      sources_out:
      - S6
      min_fault_a: 446.92
      floor_a: 136.01
      blind: false
      sGroup: 4
    - lines_out:
      - L1213
      sources_out:
      - S1
      min_fault_a: 444.41
      floor_a: 81.93
      blind: false
      sGroup: 4
    - lines_out:
      - L1213
      sources_out:
      - S8
      min_fault_a: 442.29
      floor_a: 114.61
      blind: false
      sGroup: 4
    - lines_out:
      - L34
      sources_out:
      - S6
      min_fault_a: 441.4
      floor_a: 115.23
      blind: false
      sGroup: 4
    - lines_out:
      - L1213
      sources_out:
      - S3
      min_fault_a: 439.01
      floor_a: 113.03
      blind: false
      sGroup: 4
    - lines_out:
      - L1011
      sources_out:
      - S6
      min_fault_a: 437.66
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L1213
      sources_out:
      - S2
      min_fault_a: 432.87
      floor_a: 94.62
      blind: false
      sGroup: 4
    - lines_out:
      - L1213
      sources_out: []
      min_fault_a: 431.84
      floor_a: 83.28
      blind: false
      sGroup: 4
    - lines_out: []
      sources_out:
      - S6
      min_fault_a: 430.72
      floor_a: 266.54
      blind: false
      sGroup: 4
    - lines_out:
      - L910
      sources_out:
      - S6
      min_fault_a: 424.15
      floor_a: 186.64
      blind: false
      sGroup: 4
    - lines_out:
      - L23
      sources_out:
      - S6
      min_fault_a: 423.95
      floor_a: 72.27
      blind: false
      sGroup: 4
    - lines_out:
      - L25
      sources_out:
      - S6
      min_fault_a: 418.91
      floor_a: 70.12
      blind: false
      sGroup: 4
    - lines_out:
      - L12
      sources_out:
      - S6
      min_fault_a: 411.86
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L612
      sources_out:
      - S6
      min_fault_a: 396.55
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L1213
      sources_out:
      - S6
      min_fault_a: 392.85
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L613
      sources_out:
      - S1
      min_fault_a: 382.8
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L613
      sources_out:
      - S8
      min_fault_a: 382.63
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L613
      sources_out:
      - S3
      min_fault_a: 379.98
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L613
      sources_out:
      - S2
      min_fault_a: 374.85
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L613
      sources_out: []
      min_fault_a: 374.08
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L15
      sources_out:
      - S6
      min_fault_a: 335.38
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L613
      sources_out:
      - S6
      min_fault_a: 317.22
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L56
      sources_out:
      - S6
      min_fault_a: 153.18
      floor_a: 50.0
      blind: false
      sGroup: 7
  R136:
    relay: R136
    width_a: 35.0
    groups:
    - sGroup: 1
      lower_a: 315.28
      upper_a: 350.28
      StrVal: 304.66
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 2
      lower_a: 280.28
      upper_a: 315.28
      StrVal: 159.33
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 3
      lower_a: 245.28
      upper_a: 280.28
      StrVal: 136.94
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 4
      lower_a: 210.28
      upper_a: 245.28
      StrVal: 163.78
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 5
      lower_a: 175.28
      upper_a: 210.28
      StrVal: 151.9
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 6
      lower_a: 140.28
      upper_a: 175.28
      StrVal: 70.14
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 7
      lower_a: 105.28
      upper_a: 140.28
      StrVal: 52.64
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 8
      lower_a: 70.28
      upper_a: 105.28
      StrVal: 57.73
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 9
      lower_a: 307.5
      upper_a: 342.5
      StrVal: 307.5
      TmMult: 0.025
      curve: standard inverse/IEC
    selection:
    - lines_out:
      - L611
      sources_out:
      - S6
      min_fault_a: 350.28
      floor_a: 304.66
      blind: false
      sGroup: 1
    - lines_out:
      - L1011
      sources_out:
      - S6
      min_fault_a: 344.52
      floor_a: 50.0
      blind: false
      sGroup: 1
    - lines_out:
      - L910
      sources_out:
      - S6
      min_fault_a: 337.17
      floor_a: 50.0
      blind: false
      sGroup: 1
    - lines_out:
      - L612
      sources_out:
      - S6
      min_fault_a: 289.93
      floor_a: 307.5
      blind: true
      sGroup: 9
    - lines_out:
      - L1213
      sources_out:
      - S6
      min_fault_a: 289.53
      floor_a: 50.0
      blind: false
      sGroup: 2
    - lines_out:
      - L56
      sources_out:
      - S6
      min_fault_a: 286.64
      floor_a: 159.33
      blind: false
      sGroup: 2
    - lines_out:
      - L611
      sources_out: []
      min_fault_a: 284.71
      floor_a: 140.01
      blind: false
      sGroup: 2
    - lines_out:
      - L1011
      sources_out: []
      min_fault_a: 276.69
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out:
      - L910
      sources_out: []
      min_fault_a: 266.21
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out:
      - L910
      sources_out:
      - S8
      min_fault_a: 261.58
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out:
      - L1011
      sources_out:
      - S8
      min_fault_a: 250.67
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out:
      - L910
      sources_out:
      - S1
      min_fault_a: 249.01
      floor_a: 66.06
      blind: false
      sGroup: 3
    - lines_out:
      - L611
      sources_out:
      - S2
      min_fault_a: 248.52
      floor_a: 136.94
      blind: false
      sGroup: 3
    - lines_out:
      - L910
      sources_out:
      - S2
      min_fault_a: 242.83
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L1213
      sources_out:
      - S8
      min_fault_a: 240.56
      floor_a: 88.27
      blind: false
      sGroup: 4
    - lines_out:
      - L1011
      sources_out:
      - S2
      min_fault_a: 239.72
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L1011
      sources_out:
      - S1
      min_fault_a: 238.59
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L611
      sources_out:
      - S8
      min_fault_a: 237.32
      floor_a: 140.44
      blind: false
      sGroup: 4
    - lines_out:
      - L612
      sources_out:
      - S8
      min_fault_a: 234.12
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L1213
      sources_out:
      - S1
      min_fault_a: 229.26
      floor_a: 163.78
      blind: false
      sGroup: 4
    - lines_out:
      - L612
      sources_out: []
      min_fault_a: 228.43
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L1213
      sources_out: []
      min_fault_a: 227.56
      floor_a: 98.15
      blind: false
      sGroup: 4
    - lines_out:
      - L612
      sources_out:
      - S1
      min_fault_a: 227.51
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L611
      sources_out:
      - S1
      min_fault_a: 226.77
      floor_a: 119.23
      blind: false
      sGroup: 4
    - lines_out:
      - L910
      sources_out:
      - S3
      min_fault_a: 226.18
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L56
      sources_out:
      - S8
      min_fault_a: 221.74
      floor_a: 146.85
      blind: false
      sGroup: 4
    - lines_out:
      - L1011
      sources_out:
      - S3
      min_fault_a: 218.87
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L45
      sources_out:
      - S6
      min_fault_a: 216.87
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L78
      sources_out:
      - S6
      min_fault_a: 215.88
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L25
      sources_out:
      - S6
      min_fault_a: 215.75
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L612
      sources_out:
      - S2
      min_fault_a: 215.68
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L1213
      sources_out:
      - S2
      min_fault_a: 215.39
      floor_a: 91.67
      blind: false
      sGroup: 4
    - lines_out:
      - L47
      sources_out:
      - S6
      min_fault_a: 213.92
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L611
      sources_out:
      - S3
      min_fault_a: 212.45
      floor_a: 157.01
      blind: false
      sGroup: 4
    - lines_out:
      - L23
      sources_out:
      - S6
      min_fault_a: 211.62
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L15
      sources_out:
      - S6
      min_fault_a: 210.47
      floor_a: 52.47
      blind: false
      sGroup: 4
    - lines_out: []
      sources_out:
      - S6
      min_fault_a: 210.27
      floor_a: 58.31
      blind: false
      sGroup: 5
    - lines_out:
      - L612
      sources_out:
      - S3
      min_fault_a: 205.38
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L1213
      sources_out:
      - S3
      min_fault_a: 205.31
      floor_a: 77.11
      blind: false
      sGroup: 5
    - lines_out:
      - L12
      sources_out:
      - S6
      min_fault_a: 205.19
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L24
      sources_out:
      - S6
      min_fault_a: 198.11
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L34
      sources_out:
      - S6
      min_fault_a: 197.49
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L56
      sources_out: []
      min_fault_a: 194.43
      floor_a: 151.9
      blind: false
      sGroup: 5
    - lines_out:
      - L79
      sources_out:
      - S6
      min_fault_a: 194.02
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L56
      sources_out:
      - S1
      min_fault_a: 193.22
      floor_a: 117.15
      blind: false
      sGroup: 5
    - lines_out:
      - L25
      sources_out:
      - S8
      min_fault_a: 184.88
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L56
      sources_out:
      - S2
      min_fault_a: 184.07
      floor_a: 147.03
      blind: false
      sGroup: 5
    - lines_out:
      - L49
      sources_out:
      - S6
      min_fault_a: 183.67
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L47
      sources_out: []
      min_fault_a: 180.57
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L45
      sources_out:
      - S1
      min_fault_a: 178.65
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L45
      sources_out: []
      min_fault_a: 177.14
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L23
      sources_out:
      - S8
      min_fault_a: 174.99
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L56
      sources_out:
      - S3
      min_fault_a: 174.14
      floor_a: 148.58
      blind: true
      sGroup: 5
    - lines_out:
      - L47
      sources_out:
      - S1
      min_fault_a: 173.95
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L78
      sources_out: []
      min_fault_a: 172.92
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L78
      sources_out:
      - S8
      min_fault_a: 172.92
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out: []
      sources_out:
      - S8
      min_fault_a: 172.92
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L47
      sources_out:
      - S2
      min_fault_a: 172.79
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L25
      sources_out: []
      min_fault_a: 170.91
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L45
      sources_out:
      - S8
      min_fault_a: 170.66
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L23
      sources_out:
      - S1
      min_fault_a: 169.46
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L25
      sources_out:
      - S1
      min_fault_a: 168.96
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L12
      sources_out: []
      min_fault_a: 168.88
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L23
      sources_out: []
      min_fault_a: 168.83
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out: []
      sources_out:
      - S1
      min_fault_a: 167.41
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L12
      sources_out:
      - S1
      min_fault_a: 167.28
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L15
      sources_out:
      - S1
      min_fault_a: 167.28
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out: []
      sources_out: []
      min_fault_a: 165.89
      floor_a: 69.94
      blind: false
      sGroup: 6
    - lines_out:
      - L45
      sources_out:
      - S2
      min_fault_a: 165.59
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L47
      sources_out:
      - S3
      min_fault_a: 164.27
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L15
      sources_out: []
      min_fault_a: 162.02
      floor_a: 65.92
      blind: false
      sGroup: 6
    - lines_out:
      - L24
      sources_out:
      - S1
      min_fault_a: 160.82
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L23
      sources_out:
      - S2
      min_fault_a: 160.39
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L12
      sources_out:
      - S8
      min_fault_a: 159.89
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L78
      sources_out:
      - S2
      min_fault_a: 159.58
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L79
      sources_out: []
      min_fault_a: 159.37
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L24
      sources_out: []
      min_fault_a: 158.56
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L25
      sources_out:
      - S2
      min_fault_a: 158.51
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out: []
      sources_out:
      - S2
      min_fault_a: 157.22
      floor_a: 61.16
      blind: false
      sGroup: 6
    - lines_out:
      - L47
      sources_out:
      - S8
      min_fault_a: 155.37
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L34
      sources_out:
      - S1
      min_fault_a: 155.11
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L34
      sources_out: []
      min_fault_a: 154.77
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L24
      sources_out:
      - S2
      min_fault_a: 154.23
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L15
      sources_out:
      - S2
      min_fault_a: 154.05
      floor_a: 57.46
      blind: false
      sGroup: 6
    - lines_out:
      - L45
      sources_out:
      - S3
      min_fault_a: 153.48
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L12
      sources_out:
      - S2
      min_fault_a: 151.96
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L25
      sources_out:
      - S3
      min_fault_a: 151.46
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L79
      sources_out:
      - S2
      min_fault_a: 151.26
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out: []
      sources_out:
      - S3
      min_fault_a: 150.04
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L15
      sources_out:
      - S8
      min_fault_a: 149.47
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L34
      sources_out:
      - S3
      min_fault_a: 148.16
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L15
      sources_out:
      - S3
      min_fault_a: 147.72
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L49
      sources_out:
      - S1
      min_fault_a: 147.07
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L34
      sources_out:
      - S2
      min_fault_a: 146.75
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L24
      sources_out:
      - S8
      min_fault_a: 145.86
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L23
      sources_out:
      - S3
      min_fault_a: 145.47
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L49
      sources_out:
      - S8
      min_fault_a: 144.76
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L49
      sources_out: []
      min_fault_a: 144.66
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L12
      sources_out:
      - S3
      min_fault_a: 144.14
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L24
      sources_out:
      - S3
      min_fault_a: 141.89
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L34
      sources_out:
      - S8
      min_fault_a: 141.83
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L79
      sources_out:
      - S8
      min_fault_a: 140.71
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L49
      sources_out:
      - S2
      min_fault_a: 137.58
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L79
      sources_out:
      - S3
      min_fault_a: 136.26
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L78
      sources_out:
      - S3
      min_fault_a: 135.25
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L79
      sources_out:
      - S1
      min_fault_a: 134.95
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L78
      sources_out:
      - S1
      min_fault_a: 134.57
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L49
      sources_out:
      - S3
      min_fault_a: 132.71
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L1314
      sources_out:
      - S1
      min_fault_a: 78.52
      floor_a: 57.73
      blind: false
      sGroup: 8
    - lines_out:
      - L1314
      sources_out: []
      min_fault_a: 76.91
      floor_a: 50.0
      blind: false
      sGroup: 8
    - lines_out:
      - L1314
      sources_out:
      - S2
      min_fault_a: 76.24
      floor_a: 50.0
      blind: false
      sGroup: 8
    - lines_out:
      - L1314
      sources_out:
      - S8
      min_fault_a: 76.23
      floor_a: 50.0
      blind: false
      sGroup: 8
    - lines_out:
      - L1314
      sources_out:
      - S3
      min_fault_a: 75.82
      floor_a: 50.0
      blind: false
      sGroup: 8
    - lines_out:
      - L1314
      sources_out:
      - S6
      min_fault_a: 72.86
      floor_a: 50.0
      blind: false
      sGroup: 8
    - lines_out:
      - L914
      sources_out:
      - S1
      min_fault_a: 56.91
      floor_a: 50.0
      blind: true
      sGroup: 7
    - lines_out:
      - L914
      sources_out: []
      min_fault_a: 55.72
      floor_a: 50.0
      blind: true
      sGroup: 7
    - lines_out:
      - L914
      sources_out:
      - S2
      min_fault_a: 55.24
      floor_a: 50.0
      blind: true
      sGroup: 7
    - lines_out:
      - L914
      sources_out:
      - S8
      min_fault_a: 55.23
      floor_a: 50.0
      blind: true
      sGroup: 7
    - lines_out:
      - L914
      sources_out:
      - S3
      min_fault_a: 54.93
      floor_a: 50.0
      blind: true
      sGroup: 7
    - lines_out:
      - L914
      sources_out:
      - S6
      min_fault_a: 52.93
      floor_a: 50.0
      blind: true
      sGroup: 7
  R1413:
    relay: R1413
    width_a: 55.0
    groups:
    - sGroup: 1
      lower_a: 507.0
      upper_a: 562.0
      StrVal: 474.2
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 2
      lower_a: 452.0
      upper_a: 507.0
      StrVal: 415.82
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 3
      lower_a: 397.0
      upper_a: 452.0
      StrVal: 396.88
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 4
      lower_a: 342.0
      upper_a: 397.0
      StrVal: 243.04
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 5
      lower_a: 287.0
      upper_a: 342.0
      StrVal: 143.5
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 6
      lower_a: 67.0
      upper_a: 122.0
      StrVal: 50.0
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 7
      lower_a: 354.62
      upper_a: 409.62
      StrVal: 354.62
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 8
      lower_a: 427.75
      upper_a: 482.75
      StrVal: 427.75
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 9
      lower_a: 428.31
      upper_a: 483.31
      StrVal: 428.31
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 10
      lower_a: 487.93
      upper_a: 542.9300000000001
      StrVal: 487.93
      TmMult: 0.025
      curve: standard inverse/IEC
    selection:
    - lines_out:
      - L910
      sources_out:
      - S6
      min_fault_a: 562.0
      floor_a: 213.08
      blind: false
      sGroup: 1
    - lines_out:
      - L611
      sources_out:
      - S6
      min_fault_a: 552.83
      floor_a: 250.09
      blind: false
      sGroup: 1
    - lines_out:
      - L56
      sources_out:
      - S6
      min_fault_a: 549.99
      floor_a: 246.97
      blind: false
      sGroup: 1
    - lines_out:
      - L1011
      sources_out:
      - S6
      min_fault_a: 548.48
      floor_a: 106.57
      blind: false
      sGroup: 1
    - lines_out:
      - L613
      sources_out:
      - S6
      min_fault_a: 545.56
      floor_a: 474.2
      blind: false
      sGroup: 1
    - lines_out:
      - L613
      sources_out:
      - S1
      min_fault_a: 521.59
      floor_a: 284.94
      blind: false
      sGroup: 1
    - lines_out:
      - L613
      sources_out: []
      min_fault_a: 514.96
      floor_a: 415.92
      blind: false
      sGroup: 1
    - lines_out:
      - L613
      sources_out:
      - S8
      min_fault_a: 512.46
      floor_a: 423.27
      blind: false
      sGroup: 1
    - lines_out:
      - L910
      sources_out:
      - S8
      min_fault_a: 494.54
      floor_a: 126.54
      blind: false
      sGroup: 2
    - lines_out:
      - L613
      sources_out:
      - S2
      min_fault_a: 493.93
      floor_a: 415.82
      blind: false
      sGroup: 2
    - lines_out:
      - L78
      sources_out:
      - S6
      min_fault_a: 490.6
      floor_a: 50.0
      blind: false
      sGroup: 2
    - lines_out:
      - L1011
      sources_out:
      - S8
      min_fault_a: 485.36
      floor_a: 100.78
      blind: false
      sGroup: 2
    - lines_out:
      - L612
      sources_out:
      - S6
      min_fault_a: 484.95
      floor_a: 404.15
      blind: false
      sGroup: 2
    - lines_out:
      - L1213
      sources_out:
      - S6
      min_fault_a: 480.9
      floor_a: 487.93
      blind: true
      sGroup: 10
    - lines_out:
      - L56
      sources_out:
      - S8
      min_fault_a: 480.18
      floor_a: 232.2
      blind: false
      sGroup: 2
    - lines_out:
      - L613
      sources_out:
      - S3
      min_fault_a: 478.84
      floor_a: 462.16
      blind: true
      sGroup: 1
    - lines_out:
      - L611
      sources_out:
      - S8
      min_fault_a: 471.85
      floor_a: 228.07
      blind: false
      sGroup: 2
    - lines_out:
      - L25
      sources_out:
      - S6
      min_fault_a: 469.8
      floor_a: 87.79
      blind: false
      sGroup: 2
    - lines_out:
      - L910
      sources_out:
      - S1
      min_fault_a: 469.06
      floor_a: 110.19
      blind: false
      sGroup: 2
    - lines_out:
      - L611
      sources_out: []
      min_fault_a: 468.54
      floor_a: 223.2
      blind: false
      sGroup: 2
    - lines_out:
      - L910
      sources_out: []
      min_fault_a: 467.44
      floor_a: 117.15
      blind: false
      sGroup: 2
    - lines_out:
      - L1011
      sources_out: []
      min_fault_a: 462.71
      floor_a: 92.69
      blind: false
      sGroup: 2
    - lines_out:
      - L47
      sources_out:
      - S6
      min_fault_a: 458.5
      floor_a: 50.0
      blind: false
      sGroup: 2
    - lines_out:
      - L23
      sources_out:
      - S6
      min_fault_a: 455.01
      floor_a: 71.51
      blind: false
      sGroup: 2
    - lines_out:
      - L1011
      sources_out:
      - S1
      min_fault_a: 454.99
      floor_a: 120.79
      blind: false
      sGroup: 2
    - lines_out: []
      sources_out:
      - S6
      min_fault_a: 452.8
      floor_a: 409.71
      blind: false
      sGroup: 2
    - lines_out:
      - L79
      sources_out:
      - S6
      min_fault_a: 443.68
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out:
      - L611
      sources_out:
      - S1
      min_fault_a: 442.13
      floor_a: 167.07
      blind: false
      sGroup: 3
    - lines_out:
      - L45
      sources_out:
      - S6
      min_fault_a: 441.48
      floor_a: 60.65
      blind: false
      sGroup: 3
    - lines_out:
      - L612
      sources_out:
      - S1
      min_fault_a: 439.64
      floor_a: 252.62
      blind: false
      sGroup: 3
    - lines_out:
      - L612
      sources_out:
      - S8
      min_fault_a: 438.19
      floor_a: 361.5
      blind: false
      sGroup: 3
    - lines_out:
      - L910
      sources_out:
      - S2
      min_fault_a: 437.15
      floor_a: 138.51
      blind: false
      sGroup: 3
    - lines_out:
      - L56
      sources_out: []
      min_fault_a: 433.99
      floor_a: 239.69
      blind: false
      sGroup: 3
    - lines_out:
      - L612
      sources_out: []
      min_fault_a: 432.2
      floor_a: 355.48
      blind: false
      sGroup: 3
    - lines_out:
      - L56
      sources_out:
      - S1
      min_fault_a: 431.72
      floor_a: 164.93
      blind: false
      sGroup: 3
    - lines_out:
      - L1213
      sources_out:
      - S1
      min_fault_a: 431.08
      floor_a: 306.9
      blind: false
      sGroup: 3
    - lines_out:
      - L1213
      sources_out:
      - S8
      min_fault_a: 430.6
      floor_a: 433.77
      blind: true
      sGroup: 1
    - lines_out:
      - L15
      sources_out:
      - S6
      min_fault_a: 429.08
      floor_a: 93.72
      blind: false
      sGroup: 3
    - lines_out:
      - L12
      sources_out:
      - S6
      min_fault_a: 425.78
      floor_a: 57.84
      blind: false
      sGroup: 3
    - lines_out:
      - L1011
      sources_out:
      - S2
      min_fault_a: 425.23
      floor_a: 102.0
      blind: false
      sGroup: 3
    - lines_out:
      - L1213
      sources_out: []
      min_fault_a: 424.85
      floor_a: 427.75
      blind: true
      sGroup: 8
    - lines_out:
      - L25
      sources_out:
      - S8
      min_fault_a: 424.37
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out:
      - L611
      sources_out:
      - S2
      min_fault_a: 422.81
      floor_a: 222.05
      blind: false
      sGroup: 3
    - lines_out:
      - L910
      sources_out:
      - S3
      min_fault_a: 422.04
      floor_a: 123.5
      blind: false
      sGroup: 3
    - lines_out:
      - L45
      sources_out:
      - S1
      min_fault_a: 417.62
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out:
      - L612
      sources_out:
      - S2
      min_fault_a: 416.2
      floor_a: 356.77
      blind: false
      sGroup: 3
    - lines_out:
      - L47
      sources_out: []
      min_fault_a: 415.91
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out:
      - L56
      sources_out:
      - S2
      min_fault_a: 414.63
      floor_a: 232.5
      blind: false
      sGroup: 3
    - lines_out:
      - L24
      sources_out:
      - S6
      min_fault_a: 411.57
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out:
      - L45
      sources_out: []
      min_fault_a: 411.2
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out:
      - L34
      sources_out:
      - S6
      min_fault_a: 410.61
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out:
      - L25
      sources_out:
      - S1
      min_fault_a: 409.24
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out:
      - L23
      sources_out:
      - S8
      min_fault_a: 409.14
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out:
      - L23
      sources_out:
      - S1
      min_fault_a: 408.62
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out:
      - L78
      sources_out: []
      min_fault_a: 407.84
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out:
      - L78
      sources_out:
      - S8
      min_fault_a: 407.84
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out: []
      sources_out:
      - S8
      min_fault_a: 407.84
      floor_a: 359.55
      blind: false
      sGroup: 3
    - lines_out:
      - L12
      sources_out: []
      min_fault_a: 407.26
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out:
      - L12
      sources_out:
      - S1
      min_fault_a: 406.8
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out:
      - L15
      sources_out:
      - S1
      min_fault_a: 406.8
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out:
      - L47
      sources_out:
      - S1
      min_fault_a: 406.7
      floor_a: 88.92
      blind: false
      sGroup: 3
    - lines_out:
      - L23
      sources_out: []
      min_fault_a: 406.66
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out:
      - L1011
      sources_out:
      - S3
      min_fault_a: 406.18
      floor_a: 103.18
      blind: false
      sGroup: 3
    - lines_out: []
      sources_out:
      - S1
      min_fault_a: 405.56
      floor_a: 303.06
      blind: false
      sGroup: 3
    - lines_out:
      - L1213
      sources_out:
      - S2
      min_fault_a: 405.35
      floor_a: 428.31
      blind: true
      sGroup: 9
    - lines_out:
      - L612
      sources_out:
      - S3
      min_fault_a: 404.21
      floor_a: 396.88
      blind: false
      sGroup: 3
    - lines_out:
      - L25
      sources_out: []
      min_fault_a: 403.58
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out:
      - L47
      sources_out:
      - S2
      min_fault_a: 402.3
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out: []
      sources_out: []
      min_fault_a: 401.96
      floor_a: 354.31
      blind: false
      sGroup: 3
    - lines_out:
      - L611
      sources_out:
      - S3
      min_fault_a: 400.3
      floor_a: 255.05
      blind: false
      sGroup: 3
    - lines_out:
      - L56
      sources_out:
      - S3
      min_fault_a: 396.88
      floor_a: 243.04
      blind: false
      sGroup: 4
    - lines_out:
      - L15
      sources_out: []
      min_fault_a: 395.49
      floor_a: 89.28
      blind: false
      sGroup: 4
    - lines_out:
      - L45
      sources_out:
      - S8
      min_fault_a: 395.4
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L49
      sources_out:
      - S6
      min_fault_a: 394.21
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L1213
      sources_out:
      - S3
      min_fault_a: 393.38
      floor_a: 469.86
      blind: true
      sGroup: 1
    - lines_out:
      - L23
      sources_out:
      - S2
      min_fault_a: 391.18
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L45
      sources_out:
      - S2
      min_fault_a: 391.09
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L24
      sources_out:
      - S1
      min_fault_a: 390.6
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L25
      sources_out:
      - S2
      min_fault_a: 387.78
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out: []
      sources_out:
      - S2
      min_fault_a: 386.05
      floor_a: 354.62
      blind: true
      sGroup: 7
    - lines_out:
      - L47
      sources_out:
      - S3
      min_fault_a: 385.84
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L12
      sources_out:
      - S8
      min_fault_a: 385.11
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L34
      sources_out:
      - S1
      min_fault_a: 383.61
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L24
      sources_out: []
      min_fault_a: 383.43
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L78
      sources_out:
      - S2
      min_fault_a: 382.09
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L15
      sources_out:
      - S2
      min_fault_a: 378.8
      floor_a: 75.71
      blind: false
      sGroup: 4
    - lines_out:
      - L34
      sources_out: []
      min_fault_a: 377.82
      floor_a: 68.62
      blind: false
      sGroup: 4
    - lines_out:
      - L79
      sources_out: []
      min_fault_a: 377.1
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L24
      sources_out:
      - S2
      min_fault_a: 375.87
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L12
      sources_out:
      - S2
      min_fault_a: 373.79
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L25
      sources_out:
      - S3
      min_fault_a: 372.44
      floor_a: 58.35
      blind: false
      sGroup: 4
    - lines_out: []
      sources_out:
      - S3
      min_fault_a: 370.62
      floor_a: 392.97
      blind: true
      sGroup: 3
    - lines_out:
      - L45
      sources_out:
      - S3
      min_fault_a: 370.3
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L47
      sources_out:
      - S8
      min_fault_a: 369.16
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L15
      sources_out:
      - S3
      min_fault_a: 367.16
      floor_a: 59.25
      blind: false
      sGroup: 4
    - lines_out:
      - L15
      sources_out:
      - S8
      min_fault_a: 365.42
      floor_a: 60.94
      blind: false
      sGroup: 4
    - lines_out:
      - L34
      sources_out:
      - S3
      min_fault_a: 363.04
      floor_a: 77.57
      blind: false
      sGroup: 4
    - lines_out:
      - L23
      sources_out:
      - S3
      min_fault_a: 362.95
      floor_a: 52.08
      blind: false
      sGroup: 4
    - lines_out:
      - L49
      sources_out:
      - S1
      min_fault_a: 362.65
      floor_a: 91.07
      blind: false
      sGroup: 4
    - lines_out:
      - L34
      sources_out:
      - S2
      min_fault_a: 362.49
      floor_a: 70.51
      blind: false
      sGroup: 4
    - lines_out:
      - L79
      sources_out:
      - S2
      min_fault_a: 361.82
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L12
      sources_out:
      - S3
      min_fault_a: 360.36
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L24
      sources_out:
      - S8
      min_fault_a: 356.91
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L49
      sources_out: []
      min_fault_a: 355.19
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L49
      sources_out:
      - S8
      min_fault_a: 353.22
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L24
      sources_out:
      - S3
      min_fault_a: 351.96
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L34
      sources_out:
      - S8
      min_fault_a: 350.45
      floor_a: 64.69
      blind: false
      sGroup: 4
    - lines_out:
      - L79
      sources_out:
      - S1
      min_fault_a: 345.21
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L49
      sources_out:
      - S2
      min_fault_a: 345.18
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L79
      sources_out:
      - S8
      min_fault_a: 345.08
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L79
      sources_out:
      - S3
      min_fault_a: 339.27
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L78
      sources_out:
      - S1
      min_fault_a: 338.82
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L78
      sources_out:
      - S3
      min_fault_a: 338.26
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L49
      sources_out:
      - S3
      min_fault_a: 332.01
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L914
      sources_out:
      - S1
      min_fault_a: 77.16
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L914
      sources_out: []
      min_fault_a: 75.55
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L914
      sources_out:
      - S2
      min_fault_a: 74.89
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L914
      sources_out:
      - S8
      min_fault_a: 74.88
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L914
      sources_out:
      - S3
      min_fault_a: 74.47
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L914
      sources_out:
      - S6
      min_fault_a: 72.16
      floor_a: 50.0
      blind: false
      sGroup: 6
  R149:
    relay: R149
    width_a: 45.0
    groups:
    - sGroup: 1
      lower_a: 445.47
      upper_a: 490.47
      StrVal: 222.74
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 2
      lower_a: 400.47
      upper_a: 445.47
      StrVal: 200.24
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 3
      lower_a: 355.47
      upper_a: 400.47
      StrVal: 177.74
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 4
      lower_a: 310.47
      upper_a: 355.47
      StrVal: 247.44
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 5
      lower_a: 265.47
      upper_a: 310.47
      StrVal: 248.57
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 6
      lower_a: 220.47
      upper_a: 265.47
      StrVal: 206.29
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 7
      lower_a: 175.47
      upper_a: 220.47
      StrVal: 87.74
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 8
      lower_a: 130.47
      upper_a: 175.47
      StrVal: 65.24
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 9
      lower_a: 50.0
      upper_a: 95.0
      StrVal: 50.0
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 10
      lower_a: 56.5
      upper_a: 101.5
      StrVal: 56.5
      TmMult: 0.025
      curve: standard inverse/IEC
    selection:
    - lines_out:
      - L611
      sources_out:
      - S8
      min_fault_a: 490.47
      floor_a: 158.02
      blind: false
      sGroup: 1
    - lines_out:
      - L611
      sources_out:
      - S3
      min_fault_a: 486.48
      floor_a: 155.41
      blind: false
      sGroup: 1
    - lines_out:
      - L611
      sources_out:
      - S1
      min_fault_a: 479.41
      floor_a: 101.57
      blind: false
      sGroup: 1
    - lines_out:
      - L611
      sources_out:
      - S2
      min_fault_a: 473.39
      floor_a: 124.09
      blind: false
      sGroup: 1
    - lines_out:
      - L611
      sources_out: []
      min_fault_a: 471.85
      floor_a: 104.65
      blind: false
      sGroup: 1
    - lines_out:
      - L1011
      sources_out:
      - S8
      min_fault_a: 459.83
      floor_a: 50.0
      blind: false
      sGroup: 1
    - lines_out:
      - L1011
      sources_out:
      - S3
      min_fault_a: 455.75
      floor_a: 50.0
      blind: false
      sGroup: 1
    - lines_out:
      - L1011
      sources_out:
      - S1
      min_fault_a: 447.66
      floor_a: 50.0
      blind: false
      sGroup: 1
    - lines_out:
      - L1011
      sources_out:
      - S2
      min_fault_a: 442.33
      floor_a: 50.0
      blind: false
      sGroup: 2
    - lines_out:
      - L1011
      sources_out: []
      min_fault_a: 441.7
      floor_a: 50.0
      blind: false
      sGroup: 2
    - lines_out:
      - L910
      sources_out:
      - S8
      min_fault_a: 417.24
      floor_a: 147.64
      blind: false
      sGroup: 2
    - lines_out:
      - L910
      sources_out:
      - S3
      min_fault_a: 413.18
      floor_a: 160.56
      blind: false
      sGroup: 2
    - lines_out:
      - L910
      sources_out:
      - S1
      min_fault_a: 404.25
      floor_a: 148.05
      blind: false
      sGroup: 2
    - lines_out:
      - L910
      sources_out: []
      min_fault_a: 399.43
      floor_a: 146.14
      blind: false
      sGroup: 3
    - lines_out:
      - L910
      sources_out:
      - S2
      min_fault_a: 399.41
      floor_a: 142.88
      blind: false
      sGroup: 3
    - lines_out:
      - L79
      sources_out:
      - S1
      min_fault_a: 346.53
      floor_a: 208.23
      blind: false
      sGroup: 4
    - lines_out:
      - L79
      sources_out:
      - S3
      min_fault_a: 346.49
      floor_a: 237.95
      blind: false
      sGroup: 4
    - lines_out:
      - L79
      sources_out:
      - S8
      min_fault_a: 344.72
      floor_a: 229.83
      blind: false
      sGroup: 4
    - lines_out:
      - L78
      sources_out:
      - S3
      min_fault_a: 344.63
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L49
      sources_out:
      - S8
      min_fault_a: 344.2
      floor_a: 182.6
      blind: false
      sGroup: 4
    - lines_out:
      - L47
      sources_out:
      - S8
      min_fault_a: 344.09
      floor_a: 186.36
      blind: false
      sGroup: 4
    - lines_out:
      - L45
      sources_out:
      - S3
      min_fault_a: 342.87
      floor_a: 55.48
      blind: false
      sGroup: 4
    - lines_out:
      - L34
      sources_out:
      - S8
      min_fault_a: 341.43
      floor_a: 79.29
      blind: false
      sGroup: 4
    - lines_out:
      - L45
      sources_out:
      - S8
      min_fault_a: 341.12
      floor_a: 56.41
      blind: false
      sGroup: 4
    - lines_out:
      - L24
      sources_out:
      - S8
      min_fault_a: 340.8
      floor_a: 102.88
      blind: false
      sGroup: 4
    - lines_out:
      - L79
      sources_out:
      - S2
      min_fault_a: 340.36
      floor_a: 225.49
      blind: false
      sGroup: 4
    - lines_out:
      - L79
      sources_out: []
      min_fault_a: 340.15
      floor_a: 217.89
      blind: false
      sGroup: 4
    - lines_out:
      - L49
      sources_out:
      - S3
      min_fault_a: 338.17
      floor_a: 197.39
      blind: false
      sGroup: 4
    - lines_out:
      - L24
      sources_out:
      - S3
      min_fault_a: 337.39
      floor_a: 97.75
      blind: false
      sGroup: 4
    - lines_out:
      - L78
      sources_out:
      - S2
      min_fault_a: 336.58
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L23
      sources_out:
      - S3
      min_fault_a: 336.49
      floor_a: 78.44
      blind: false
      sGroup: 4
    - lines_out:
      - L49
      sources_out:
      - S1
      min_fault_a: 335.93
      floor_a: 198.03
      blind: false
      sGroup: 4
    - lines_out:
      - L12
      sources_out:
      - S3
      min_fault_a: 334.25
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L12
      sources_out:
      - S8
      min_fault_a: 333.68
      floor_a: 69.43
      blind: false
      sGroup: 4
    - lines_out:
      - L34
      sources_out:
      - S1
      min_fault_a: 333.6
      floor_a: 135.59
      blind: false
      sGroup: 4
    - lines_out:
      - L78
      sources_out: []
      min_fault_a: 333.57
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L78
      sources_out:
      - S8
      min_fault_a: 333.57
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out: []
      sources_out:
      - S8
      min_fault_a: 333.57
      floor_a: 246.0
      blind: false
      sGroup: 4
    - lines_out:
      - L24
      sources_out:
      - S1
      min_fault_a: 332.36
      floor_a: 114.32
      blind: false
      sGroup: 4
    - lines_out:
      - L49
      sources_out:
      - S2
      min_fault_a: 331.73
      floor_a: 176.7
      blind: false
      sGroup: 4
    - lines_out: []
      sources_out:
      - S3
      min_fault_a: 331.13
      floor_a: 247.44
      blind: false
      sGroup: 4
    - lines_out:
      - L23
      sources_out:
      - S8
      min_fault_a: 331.05
      floor_a: 57.97
      blind: false
      sGroup: 4
    - lines_out:
      - L56
      sources_out:
      - S1
      min_fault_a: 330.29
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L34
      sources_out:
      - S3
      min_fault_a: 330.08
      floor_a: 99.28
      blind: false
      sGroup: 4
    - lines_out:
      - L45
      sources_out:
      - S1
      min_fault_a: 330.08
      floor_a: 76.35
      blind: false
      sGroup: 4
    - lines_out:
      - L49
      sources_out: []
      min_fault_a: 329.54
      floor_a: 179.16
      blind: false
      sGroup: 4
    - lines_out:
      - L34
      sources_out:
      - S2
      min_fault_a: 329.12
      floor_a: 90.33
      blind: false
      sGroup: 4
    - lines_out:
      - L56
      sources_out: []
      min_fault_a: 328.55
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L56
      sources_out:
      - S2
      min_fault_a: 328.46
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L56
      sources_out:
      - S8
      min_fault_a: 328.41
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L56
      sources_out:
      - S3
      min_fault_a: 328.35
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L45
      sources_out:
      - S2
      min_fault_a: 328.2
      floor_a: 65.1
      blind: false
      sGroup: 4
    - lines_out:
      - L25
      sources_out:
      - S3
      min_fault_a: 327.72
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out: []
      sources_out:
      - S1
      min_fault_a: 327.31
      floor_a: 235.09
      blind: false
      sGroup: 4
    - lines_out:
      - L47
      sources_out:
      - S1
      min_fault_a: 327.13
      floor_a: 186.48
      blind: false
      sGroup: 4
    - lines_out:
      - L47
      sources_out:
      - S3
      min_fault_a: 327.03
      floor_a: 188.4
      blind: false
      sGroup: 4
    - lines_out:
      - L34
      sources_out: []
      min_fault_a: 326.94
      floor_a: 86.88
      blind: false
      sGroup: 4
    - lines_out:
      - L15
      sources_out:
      - S8
      min_fault_a: 326.8
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L25
      sources_out:
      - S8
      min_fault_a: 326.79
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L12
      sources_out:
      - S2
      min_fault_a: 325.55
      floor_a: 99.69
      blind: false
      sGroup: 4
    - lines_out:
      - L24
      sources_out:
      - S2
      min_fault_a: 325.27
      floor_a: 115.6
      blind: false
      sGroup: 4
    - lines_out:
      - L12
      sources_out:
      - S1
      min_fault_a: 324.94
      floor_a: 67.82
      blind: false
      sGroup: 4
    - lines_out:
      - L15
      sources_out:
      - S1
      min_fault_a: 324.93
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L24
      sources_out: []
      min_fault_a: 324.42
      floor_a: 108.61
      blind: false
      sGroup: 4
    - lines_out:
      - L23
      sources_out:
      - S1
      min_fault_a: 323.59
      floor_a: 104.6
      blind: false
      sGroup: 4
    - lines_out: []
      sources_out:
      - S2
      min_fault_a: 323.26
      floor_a: 235.12
      blind: false
      sGroup: 4
    - lines_out: []
      sources_out: []
      min_fault_a: 321.87
      floor_a: 233.01
      blind: false
      sGroup: 4
    - lines_out:
      - L78
      sources_out:
      - S1
      min_fault_a: 321.77
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L45
      sources_out: []
      min_fault_a: 321.7
      floor_a: 75.67
      blind: false
      sGroup: 4
    - lines_out:
      - L25
      sources_out:
      - S2
      min_fault_a: 321.62
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L47
      sources_out:
      - S2
      min_fault_a: 320.94
      floor_a: 181.81
      blind: false
      sGroup: 4
    - lines_out:
      - L47
      sources_out: []
      min_fault_a: 320.87
      floor_a: 177.48
      blind: false
      sGroup: 4
    - lines_out:
      - L25
      sources_out:
      - S1
      min_fault_a: 320.77
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L12
      sources_out: []
      min_fault_a: 320.15
      floor_a: 92.19
      blind: false
      sGroup: 4
    - lines_out:
      - L15
      sources_out:
      - S3
      min_fault_a: 319.5
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L15
      sources_out: []
      min_fault_a: 318.98
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L23
      sources_out:
      - S2
      min_fault_a: 318.9
      floor_a: 64.67
      blind: false
      sGroup: 4
    - lines_out:
      - L23
      sources_out: []
      min_fault_a: 318.42
      floor_a: 58.92
      blind: false
      sGroup: 4
    - lines_out:
      - L15
      sources_out:
      - S2
      min_fault_a: 314.99
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L25
      sources_out: []
      min_fault_a: 313.9
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L1213
      sources_out:
      - S8
      min_fault_a: 307.82
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L611
      sources_out:
      - S6
      min_fault_a: 305.94
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L1213
      sources_out:
      - S3
      min_fault_a: 305.52
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L612
      sources_out:
      - S8
      min_fault_a: 305.21
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L612
      sources_out:
      - S3
      min_fault_a: 302.96
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L1213
      sources_out:
      - S1
      min_fault_a: 302.16
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L1213
      sources_out:
      - S2
      min_fault_a: 298.18
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L612
      sources_out:
      - S1
      min_fault_a: 297.98
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L1011
      sources_out:
      - S6
      min_fault_a: 297.14
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L1213
      sources_out: []
      min_fault_a: 297.07
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L612
      sources_out:
      - S2
      min_fault_a: 295.57
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L612
      sources_out: []
      min_fault_a: 292.96
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L910
      sources_out:
      - S6
      min_fault_a: 283.8
      floor_a: 162.39
      blind: false
      sGroup: 5
    - lines_out:
      - L79
      sources_out:
      - S6
      min_fault_a: 283.21
      floor_a: 248.57
      blind: false
      sGroup: 5
    - lines_out:
      - L613
      sources_out:
      - S8
      min_fault_a: 263.97
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L613
      sources_out:
      - S3
      min_fault_a: 262.01
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L613
      sources_out:
      - S1
      min_fault_a: 259.65
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L613
      sources_out:
      - S2
      min_fault_a: 255.91
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L613
      sources_out: []
      min_fault_a: 254.01
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L47
      sources_out:
      - S6
      min_fault_a: 253.43
      floor_a: 190.41
      blind: false
      sGroup: 6
    - lines_out:
      - L49
      sources_out:
      - S6
      min_fault_a: 235.96
      floor_a: 206.29
      blind: false
      sGroup: 6
    - lines_out:
      - L45
      sources_out:
      - S6
      min_fault_a: 230.13
      floor_a: 50.73
      blind: false
      sGroup: 6
    - lines_out:
      - L34
      sources_out:
      - S6
      min_fault_a: 229.85
      floor_a: 95.2
      blind: false
      sGroup: 6
    - lines_out:
      - L24
      sources_out:
      - S6
      min_fault_a: 225.6
      floor_a: 98.34
      blind: false
      sGroup: 6
    - lines_out:
      - L78
      sources_out:
      - S6
      min_fault_a: 213.27
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out: []
      sources_out:
      - S6
      min_fault_a: 200.55
      floor_a: 190.26
      blind: true
      sGroup: 2
    - lines_out:
      - L23
      sources_out:
      - S6
      min_fault_a: 197.82
      floor_a: 53.79
      blind: false
      sGroup: 7
    - lines_out:
      - L25
      sources_out:
      - S6
      min_fault_a: 197.33
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L12
      sources_out:
      - S6
      min_fault_a: 197.13
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L612
      sources_out:
      - S6
      min_fault_a: 186.9
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L1213
      sources_out:
      - S6
      min_fault_a: 186.2
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L613
      sources_out:
      - S6
      min_fault_a: 151.44
      floor_a: 50.0
      blind: false
      sGroup: 8
    - lines_out:
      - L15
      sources_out:
      - S6
      min_fault_a: 132.44
      floor_a: 50.0
      blind: false
      sGroup: 8
    - lines_out:
      - L1314
      sources_out:
      - S1
      min_fault_a: 77.12
      floor_a: 56.5
      blind: true
      sGroup: 10
    - lines_out:
      - L1314
      sources_out: []
      min_fault_a: 75.51
      floor_a: 50.0
      blind: true
      sGroup: 9
    - lines_out:
      - L1314
      sources_out:
      - S2
      min_fault_a: 74.75
      floor_a: 50.0
      blind: true
      sGroup: 9
    - lines_out:
      - L1314
      sources_out:
      - S8
      min_fault_a: 74.56
      floor_a: 50.0
      blind: true
      sGroup: 9
    - lines_out:
      - L1314
      sources_out:
      - S3
      min_fault_a: 74.17
      floor_a: 50.0
      blind: true
      sGroup: 9
    - lines_out:
      - L1314
      sources_out:
      - S6
      min_fault_a: 73.39
      floor_a: 50.0
      blind: true
      sGroup: 9
    - lines_out:
      - L56
      sources_out:
      - S6
      min_fault_a: 43.23
      floor_a: 50.0
      blind: true
      sGroup: 9
  R15:
    relay: R15
    width_a: 115.0
    groups:
    - sGroup: 1
      lower_a: 1084.11
      upper_a: 1199.11
      StrVal: 1019.15
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 2
      lower_a: 969.11
      upper_a: 1084.11
      StrVal: 964.77
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 3
      lower_a: 854.11
      upper_a: 969.11
      StrVal: 850.37
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 4
      lower_a: 164.11
      upper_a: 279.11
      StrVal: 106.7
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 5
      lower_a: 66.9
      upper_a: 181.9
      StrVal: 66.9
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 6
      lower_a: 77.7
      upper_a: 192.7
      StrVal: 77.7
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 7
      lower_a: 87.57
      upper_a: 202.57
      StrVal: 87.57
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 8
      lower_a: 232.2
      upper_a: 347.2
      StrVal: 232.2
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 9
      lower_a: 1095.82
      upper_a: 1210.82
      StrVal: 1095.82
      TmMult: 0.025
      curve: standard inverse/IEC
    selection:
    - lines_out:
      - L12
      sources_out:
      - S6
      min_fault_a: 1199.11
      floor_a: 849.95
      blind: false
      sGroup: 1
    - lines_out:
      - L25
      sources_out:
      - S6
      min_fault_a: 1166.64
      floor_a: 916.84
      blind: false
      sGroup: 1
    - lines_out:
      - L12
      sources_out:
      - S3
      min_fault_a: 1146.17
      floor_a: 850.34
      blind: false
      sGroup: 1
    - lines_out:
      - L45
      sources_out:
      - S6
      min_fault_a: 1114.27
      floor_a: 1019.15
      blind: false
      sGroup: 1
    - lines_out:
      - L78
      sources_out:
      - S6
      min_fault_a: 1112.62
      floor_a: 471.49
      blind: false
      sGroup: 1
    - lines_out:
      - L34
      sources_out:
      - S6
      min_fault_a: 1109.87
      floor_a: 850.57
      blind: false
      sGroup: 1
    - lines_out:
      - L12
      sources_out:
      - S2
      min_fault_a: 1101.2
      floor_a: 850.17
      blind: false
      sGroup: 1
    - lines_out:
      - L24
      sources_out:
      - S6
      min_fault_a: 1100.87
      floor_a: 811.79
      blind: false
      sGroup: 1
    - lines_out:
      - L79
      sources_out:
      - S6
      min_fault_a: 1095.08
      floor_a: 943.52
      blind: false
      sGroup: 1
    - lines_out:
      - L914
      sources_out:
      - S6
      min_fault_a: 1092.14
      floor_a: 959.96
      blind: false
      sGroup: 1
    - lines_out:
      - L910
      sources_out:
      - S6
      min_fault_a: 1091.62
      floor_a: 956.1
      blind: false
      sGroup: 1
    - lines_out:
      - L1314
      sources_out:
      - S6
      min_fault_a: 1090.11
      floor_a: 973.8
      blind: false
      sGroup: 1
    - lines_out:
      - L1011
      sources_out:
      - S6
      min_fault_a: 1089.34
      floor_a: 965.39
      blind: false
      sGroup: 1
    - lines_out:
      - L49
      sources_out:
      - S6
      min_fault_a: 1088.71
      floor_a: 932.17
      blind: false
      sGroup: 1
    - lines_out:
      - L1213
      sources_out:
      - S6
      min_fault_a: 1086.96
      floor_a: 984.44
      blind: false
      sGroup: 1
    - lines_out: []
      sources_out:
      - S6
      min_fault_a: 1086.62
      floor_a: 1001.98
      blind: false
      sGroup: 1
    - lines_out:
      - L613
      sources_out:
      - S6
      min_fault_a: 1086.13
      floor_a: 1000.48
      blind: false
      sGroup: 1
    - lines_out:
      - L612
      sources_out:
      - S6
      min_fault_a: 1086.03
      floor_a: 999.43
      blind: false
      sGroup: 1
    - lines_out:
      - L25
      sources_out:
      - S3
      min_fault_a: 1085.68
      floor_a: 926.97
      blind: false
      sGroup: 1
    - lines_out:
      - L47
      sources_out:
      - S6
      min_fault_a: 1085.54
      floor_a: 925.84
      blind: false
      sGroup: 1
    - lines_out:
      - L611
      sources_out:
      - S6
      min_fault_a: 1085.07
      floor_a: 998.11
      blind: false
      sGroup: 1
    - lines_out:
      - L23
      sources_out:
      - S6
      min_fault_a: 1071.6
      floor_a: 767.81
      blind: false
      sGroup: 2
    - lines_out:
      - L56
      sources_out:
      - S6
      min_fault_a: 1068.58
      floor_a: 1079.85
      blind: true
      sGroup: 9
    - lines_out:
      - L78
      sources_out:
      - S2
      min_fault_a: 1061.53
      floor_a: 271.63
      blind: false
      sGroup: 2
    - lines_out:
      - L78
      sources_out:
      - S3
      min_fault_a: 1060.86
      floor_a: 342.88
      blind: false
      sGroup: 2
    - lines_out:
      - L25
      sources_out:
      - S8
      min_fault_a: 1056.72
      floor_a: 943.32
      blind: false
      sGroup: 2
    - lines_out:
      - L45
      sources_out:
      - S3
      min_fault_a: 1053.57
      floor_a: 1035.0
      blind: true
      sGroup: 9
    - lines_out:
      - L25
      sources_out:
      - S2
      min_fault_a: 1050.98
      floor_a: 942.89
      blind: false
      sGroup: 2
    - lines_out:
      - L12
      sources_out:
      - S8
      min_fault_a: 1045.14
      floor_a: 850.31
      blind: false
      sGroup: 2
    - lines_out:
      - L24
      sources_out:
      - S3
      min_fault_a: 1039.39
      floor_a: 837.5
      blind: false
      sGroup: 2
    - lines_out:
      - L34
      sources_out:
      - S2
      min_fault_a: 1038.46
      floor_a: 885.19
      blind: false
      sGroup: 2
    - lines_out:
      - L23
      sources_out:
      - S3
      min_fault_a: 1038.45
      floor_a: 808.93
      blind: false
      sGroup: 2
    - lines_out:
      - L56
      sources_out:
      - S3
      min_fault_a: 1037.62
      floor_a: 1046.67
      blind: true
      sGroup: 9
    - lines_out:
      - L79
      sources_out:
      - S3
      min_fault_a: 1036.8
      floor_a: 939.73
      blind: false
      sGroup: 2
    - lines_out:
      - L910
      sources_out:
      - S3
      min_fault_a: 1034.1
      floor_a: 928.98
      blind: false
      sGroup: 2
    - lines_out:
      - L45
      sources_out:
      - S2
      min_fault_a: 1033.92
      floor_a: 1045.9
      blind: true
      sGroup: 9
    - lines_out:
      - L914
      sources_out:
      - S3
      min_fault_a: 1033.9
      floor_a: 931.33
      blind: false
      sGroup: 2
    - lines_out: []
      sources_out:
      - S3
      min_fault_a: 1033.69
      floor_a: 946.29
      blind: false
      sGroup: 2
    - lines_out:
      - L1213
      sources_out:
      - S3
      min_fault_a: 1033.56
      floor_a: 913.02
      blind: false
      sGroup: 2
    - lines_out:
      - L34
      sources_out:
      - S3
      min_fault_a: 1032.89
      floor_a: 888.03
      blind: false
      sGroup: 2
    - lines_out:
      - L612
      sources_out:
      - S3
      min_fault_a: 1032.65
      floor_a: 926.51
      blind: false
      sGroup: 2
    - lines_out:
      - L1011
      sources_out:
      - S3
      min_fault_a: 1032.51
      floor_a: 904.82
      blind: false
      sGroup: 2
    - lines_out:
      - L613
      sources_out:
      - S3
      min_fault_a: 1032.28
      floor_a: 934.16
      blind: false
      sGroup: 2
    - lines_out:
      - L1314
      sources_out:
      - S3
      min_fault_a: 1032.16
      floor_a: 915.23
      blind: false
      sGroup: 2
    - lines_out:
      - L49
      sources_out:
      - S3
      min_fault_a: 1032.12
      floor_a: 937.42
      blind: false
      sGroup: 2
    - lines_out:
      - L611
      sources_out:
      - S3
      min_fault_a: 1028.78
      floor_a: 931.57
      blind: false
      sGroup: 2
    - lines_out:
      - L56
      sources_out:
      - S2
      min_fault_a: 1027.52
      floor_a: 1085.31
      blind: true
      sGroup: 9
    - lines_out:
      - L24
      sources_out:
      - S2
      min_fault_a: 1027.03
      floor_a: 841.33
      blind: false
      sGroup: 2
    - lines_out:
      - L47
      sources_out:
      - S3
      min_fault_a: 1026.48
      floor_a: 941.03
      blind: false
      sGroup: 2
    - lines_out:
      - L34
      sources_out:
      - S8
      min_fault_a: 1026.01
      floor_a: 869.7
      blind: false
      sGroup: 2
    - lines_out:
      - L79
      sources_out:
      - S2
      min_fault_a: 1025.51
      floor_a: 927.97
      blind: false
      sGroup: 2
    - lines_out:
      - L910
      sources_out:
      - S2
      min_fault_a: 1023.31
      floor_a: 927.47
      blind: false
      sGroup: 2
    - lines_out:
      - L914
      sources_out:
      - S2
      min_fault_a: 1022.95
      floor_a: 930.32
      blind: false
      sGroup: 2
    - lines_out: []
      sources_out:
      - S2
      min_fault_a: 1022.26
      floor_a: 947.81
      blind: false
      sGroup: 2
    - lines_out:
      - L1213
      sources_out:
      - S2
      min_fault_a: 1022.13
      floor_a: 934.4
      blind: false
      sGroup: 2
    - lines_out:
      - L49
      sources_out:
      - S2
      min_fault_a: 1022.1
      floor_a: 925.56
      blind: false
      sGroup: 2
    - lines_out:
      - L612
      sources_out:
      - S2
      min_fault_a: 1021.32
      floor_a: 946.9
      blind: false
      sGroup: 2
    - lines_out:
      - L1011
      sources_out:
      - S2
      min_fault_a: 1020.99
      floor_a: 926.41
      blind: false
      sGroup: 2
    - lines_out:
      - L613
      sources_out:
      - S2
      min_fault_a: 1020.74
      floor_a: 953.94
      blind: false
      sGroup: 2
    - lines_out:
      - L1314
      sources_out:
      - S2
      min_fault_a: 1020.72
      floor_a: 935.78
      blind: false
      sGroup: 2
    - lines_out:
      - L45
      sources_out:
      - S8
      min_fault_a: 1019.59
      floor_a: 1058.84
      blind: true
      sGroup: 9
    - lines_out:
      - L47
      sources_out:
      - S2
      min_fault_a: 1018.39
      floor_a: 935.53
      blind: false
      sGroup: 2
    - lines_out:
      - L24
      sources_out:
      - S8
      min_fault_a: 1018.17
      floor_a: 849.53
      blind: false
      sGroup: 2
    - lines_out:
      - L611
      sources_out:
      - S2
      min_fault_a: 1016.87
      floor_a: 952.1
      blind: false
      sGroup: 2
    - lines_out:
      - L23
      sources_out:
      - S2
      min_fault_a: 1016.29
      floor_a: 815.97
      blind: false
      sGroup: 2
    - lines_out:
      - L79
      sources_out:
      - S8
      min_fault_a: 1009.32
      floor_a: 948.35
      blind: false
      sGroup: 2
    - lines_out:
      - L56
      sources_out:
      - S8
      min_fault_a: 1008.43
      floor_a: 1094.65
      blind: true
      sGroup: 9
    - lines_out:
      - L25
      sources_out: []
      min_fault_a: 1008.42
      floor_a: 950.4
      blind: false
      sGroup: 2
    - lines_out:
      - L910
      sources_out:
      - S8
      min_fault_a: 1008.4
      floor_a: 935.12
      blind: false
      sGroup: 2
    - lines_out:
      - L49
      sources_out:
      - S8
      min_fault_a: 1008.28
      floor_a: 936.89
      blind: false
      sGroup: 2
    - lines_out:
      - L914
      sources_out:
      - S8
      min_fault_a: 1007.96
      floor_a: 938.45
      blind: false
      sGroup: 2
    - lines_out:
      - L78
      sources_out: []
      min_fault_a: 1007.71
      floor_a: 131.58
      blind: false
      sGroup: 2
    - lines_out:
      - L78
      sources_out:
      - S8
      min_fault_a: 1007.71
      floor_a: 148.04
      blind: false
      sGroup: 2
    - lines_out: []
      sources_out:
      - S8
      min_fault_a: 1007.71
      floor_a: 960.62
      blind: false
      sGroup: 2
    - lines_out:
      - L47
      sources_out:
      - S8
      min_fault_a: 1007.63
      floor_a: 947.75
      blind: false
      sGroup: 2
    - lines_out:
      - L1213
      sources_out:
      - S8
      min_fault_a: 1007.55
      floor_a: 943.36
      blind: false
      sGroup: 2
    - lines_out:
      - L612
      sources_out:
      - S8
      min_fault_a: 1006.57
      floor_a: 957.81
      blind: false
      sGroup: 2
    - lines_out:
      - L613
      sources_out:
      - S8
      min_fault_a: 1005.92
      floor_a: 964.77
      blind: false
      sGroup: 2
    - lines_out:
      - L1011
      sources_out:
      - S8
      min_fault_a: 1005.91
      floor_a: 935.15
      blind: false
      sGroup: 2
    - lines_out:
      - L1314
      sources_out:
      - S8
      min_fault_a: 1005.53
      floor_a: 944.49
      blind: false
      sGroup: 2
    - lines_out:
      - L611
      sources_out:
      - S8
      min_fault_a: 1001.77
      floor_a: 962.03
      blind: false
      sGroup: 2
    - lines_out:
      - L23
      sources_out:
      - S8
      min_fault_a: 999.13
      floor_a: 814.11
      blind: false
      sGroup: 2
    - lines_out:
      - L45
      sources_out: []
      min_fault_a: 978.34
      floor_a: 1071.72
      blind: true
      sGroup: 9
    - lines_out:
      - L34
      sources_out: []
      min_fault_a: 977.09
      floor_a: 871.37
      blind: false
      sGroup: 2
    - lines_out:
      - L24
      sources_out: []
      min_fault_a: 967.97
      floor_a: 858.55
      blind: true
      sGroup: 2
    - lines_out:
      - L56
      sources_out: []
      min_fault_a: 967.16
      floor_a: 1095.82
      blind: true
      sGroup: 9
    - lines_out:
      - L79
      sources_out: []
      min_fault_a: 965.72
      floor_a: 935.6
      blind: true
      sGroup: 2
    - lines_out:
      - L910
      sources_out: []
      min_fault_a: 963.78
      floor_a: 930.37
      blind: true
      sGroup: 2
    - lines_out:
      - L914
      sources_out: []
      min_fault_a: 963.45
      floor_a: 933.39
      blind: true
      sGroup: 2
    - lines_out:
      - L49
      sources_out: []
      min_fault_a: 962.89
      floor_a: 924.64
      blind: true
      sGroup: 2
    - lines_out: []
      sources_out: []
      min_fault_a: 962.44
      floor_a: 939.7
      blind: true
      sGroup: 2
    - lines_out:
      - L1213
      sources_out: []
      min_fault_a: 962.33
      floor_a: 930.96
      blind: true
      sGroup: 2
    - lines_out:
      - L612
      sources_out: []
      min_fault_a: 961.33
      floor_a: 941.14
      blind: true
      sGroup: 2
    - lines_out:
      - L1011
      sources_out: []
      min_fault_a: 961.13
      floor_a: 924.42
      blind: true
      sGroup: 2
    - lines_out:
      - L1314
      sources_out: []
      min_fault_a: 960.83
      floor_a: 935.65
      blind: true
      sGroup: 2
    - lines_out:
      - L613
      sources_out: []
      min_fault_a: 960.74
      floor_a: 951.48
      blind: true
      sGroup: 2
    - lines_out:
      - L47
      sources_out: []
      min_fault_a: 960.58
      floor_a: 940.06
      blind: true
      sGroup: 2
    - lines_out:
      - L12
      sources_out: []
      min_fault_a: 960.54
      floor_a: 850.37
      blind: false
      sGroup: 3
    - lines_out:
      - L611
      sources_out: []
      min_fault_a: 956.83
      floor_a: 948.4
      blind: true
      sGroup: 2
    - lines_out:
      - L23
      sources_out: []
      min_fault_a: 954.55
      floor_a: 820.42
      blind: false
      sGroup: 3
    - lines_out:
      - L25
      sources_out:
      - S1
      min_fault_a: 261.19
      floor_a: 106.7
      blind: false
      sGroup: 4
    - lines_out:
      - L45
      sources_out:
      - S1
      min_fault_a: 171.37
      floor_a: 62.32
      blind: false
      sGroup: 4
    - lines_out:
      - L34
      sources_out:
      - S1
      min_fault_a: 148.96
      floor_a: 87.57
      blind: true
      sGroup: 7
    - lines_out:
      - L24
      sources_out:
      - S1
      min_fault_a: 146.86
      floor_a: 80.4
      blind: true
      sGroup: 7
    - lines_out:
      - L79
      sources_out:
      - S1
      min_fault_a: 140.85
      floor_a: 69.9
      blind: true
      sGroup: 6
    - lines_out:
      - L910
      sources_out:
      - S1
      min_fault_a: 137.9
      floor_a: 64.19
      blind: true
      sGroup: 5
    - lines_out:
      - L914
      sources_out:
      - S1
      min_fault_a: 137.13
      floor_a: 62.72
      blind: true
      sGroup: 5
    - lines_out:
      - L49
      sources_out:
      - S1
      min_fault_a: 136.89
      floor_a: 63.17
      blind: true
      sGroup: 5
    - lines_out:
      - L56
      sources_out:
      - S1
      min_fault_a: 136.37
      floor_a: 97.61
      blind: true
      sGroup: 4
    - lines_out: []
      sources_out:
      - S1
      min_fault_a: 135.57
      floor_a: 101.31
      blind: true
      sGroup: 4
    - lines_out:
      - L1213
      sources_out:
      - S1
      min_fault_a: 135.42
      floor_a: 74.14
      blind: true
      sGroup: 6
    - lines_out:
      - L612
      sources_out:
      - S1
      min_fault_a: 134.65
      floor_a: 77.7
      blind: true
      sGroup: 6
    - lines_out:
      - L613
      sources_out:
      - S1
      min_fault_a: 133.77
      floor_a: 75.99
      blind: true
      sGroup: 6
    - lines_out:
      - L1011
      sources_out:
      - S1
      min_fault_a: 133.72
      floor_a: 65.73
      blind: true
      sGroup: 5
    - lines_out:
      - L1314
      sources_out:
      - S1
      min_fault_a: 133.33
      floor_a: 66.9
      blind: true
      sGroup: 5
    - lines_out:
      - L47
      sources_out:
      - S1
      min_fault_a: 132.75
      floor_a: 59.65
      blind: true
      sGroup: 5
    - lines_out:
      - L611
      sources_out:
      - S1
      min_fault_a: 129.63
      floor_a: 74.87
      blind: true
      sGroup: 6
    - lines_out:
      - L78
      sources_out:
      - S1
      min_fault_a: 125.87
      floor_a: 63.19
      blind: true
      sGroup: 5
    - lines_out:
      - L23
      sources_out:
      - S1
      min_fault_a: 122.22
      floor_a: 50.0
      blind: true
      sGroup: 5
    - lines_out:
      - L12
      sources_out:
      - S1
      min_fault_a: 6.02
      floor_a: 232.2
      blind: true
      sGroup: 8
  R21:
    relay: R21
    width_a: 60.0
    groups:
    - sGroup: 1
      lower_a: 572.9
      upper_a: 632.9
      StrVal: 286.45
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 2
      lower_a: 452.9
      upper_a: 512.9
      StrVal: 226.45
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 3
      lower_a: 392.9
      upper_a: 452.9
      StrVal: 196.45
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 4
      lower_a: 332.9
      upper_a: 392.9
      StrVal: 166.45
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 5
      lower_a: 272.9
      upper_a: 332.9
      StrVal: 136.45
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 6
      lower_a: 212.9
      upper_a: 272.9
      StrVal: 106.45
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 7
      lower_a: 152.9
      upper_a: 212.9
      StrVal: 76.45
      TmMult: 0.025
      curve: standard inverse/IEC
    selection:
    - lines_out:
      - L15
      sources_out: []
      min_fault_a: 632.9
      floor_a: 80.97
      blind: false
      sGroup: 1
    - lines_out:
      - L15
      sources_out:
      - S1
      min_fault_a: 621.03
      floor_a: 255.19
      blind: false
      sGroup: 1
    - lines_out:
      - L15
      sources_out:
      - S8
      min_fault_a: 512.53
      floor_a: 50.0
      blind: false
      sGroup: 2
    - lines_out:
      - L15
      sources_out:
      - S2
      min_fault_a: 484.71
      floor_a: 50.0
      blind: false
      sGroup: 2
    - lines_out:
      - L34
      sources_out: []
      min_fault_a: 440.4
      floor_a: 125.04
      blind: false
      sGroup: 3
    - lines_out:
      - L34
      sources_out:
      - S1
      min_fault_a: 440.09
      floor_a: 87.57
      blind: false
      sGroup: 3
    - lines_out:
      - L45
      sources_out: []
      min_fault_a: 423.27
      floor_a: 102.37
      blind: false
      sGroup: 3
    - lines_out:
      - L45
      sources_out:
      - S1
      min_fault_a: 420.1
      floor_a: 62.32
      blind: false
      sGroup: 3
    - lines_out:
      - L79
      sources_out: []
      min_fault_a: 415.44
      floor_a: 110.53
      blind: false
      sGroup: 3
    - lines_out:
      - L79
      sources_out:
      - S1
      min_fault_a: 414.77
      floor_a: 69.91
      blind: false
      sGroup: 3
    - lines_out: []
      sources_out: []
      min_fault_a: 411.4
      floor_a: 97.99
      blind: false
      sGroup: 3
    - lines_out:
      - L1213
      sources_out: []
      min_fault_a: 411.23
      floor_a: 97.66
      blind: false
      sGroup: 3
    - lines_out:
      - L914
      sources_out: []
      min_fault_a: 410.3
      floor_a: 101.39
      blind: false
      sGroup: 3
    - lines_out:
      - L910
      sources_out: []
      min_fault_a: 410.26
      floor_a: 103.34
      blind: false
      sGroup: 3
    - lines_out:
      - L612
      sources_out: []
      min_fault_a: 410.12
      floor_a: 96.67
      blind: false
      sGroup: 3
    - lines_out:
      - L613
      sources_out: []
      min_fault_a: 409.73
      floor_a: 94.8
      blind: false
      sGroup: 3
    - lines_out:
      - L1011
      sources_out: []
      min_fault_a: 409.37
      floor_a: 93.99
      blind: false
      sGroup: 3
    - lines_out:
      - L1314
      sources_out: []
      min_fault_a: 408.97
      floor_a: 93.14
      blind: false
      sGroup: 3
    - lines_out: []
      sources_out:
      - S1
      min_fault_a: 408.83
      floor_a: 126.4
      blind: false
      sGroup: 3
    - lines_out:
      - L25
      sources_out: []
      min_fault_a: 408.82
      floor_a: 145.06
      blind: false
      sGroup: 3
    - lines_out:
      - L1213
      sources_out:
      - S1
      min_fault_a: 408.73
      floor_a: 74.13
      blind: false
      sGroup: 3
    - lines_out:
      - L612
      sources_out:
      - S1
      min_fault_a: 407.57
      floor_a: 77.59
      blind: false
      sGroup: 3
    - lines_out:
      - L914
      sources_out:
      - S1
      min_fault_a: 407.38
      floor_a: 62.72
      blind: false
      sGroup: 3
    - lines_out:
      - L910
      sources_out:
      - S1
      min_fault_a: 407.37
      floor_a: 64.19
      blind: false
      sGroup: 3
    - lines_out:
      - L25
      sources_out:
      - S1
      min_fault_a: 407.07
      floor_a: 106.7
      blind: false
      sGroup: 3
    - lines_out:
      - L613
      sources_out:
      - S1
      min_fault_a: 406.98
      floor_a: 75.96
      blind: false
      sGroup: 3
    - lines_out:
      - L1011
      sources_out:
      - S1
      min_fault_a: 406.72
      floor_a: 65.59
      blind: false
      sGroup: 3
    - lines_out:
      - L1314
      sources_out:
      - S1
      min_fault_a: 406.33
      floor_a: 66.86
      blind: false
      sGroup: 3
    - lines_out:
      - L611
      sources_out: []
      min_fault_a: 405.42
      floor_a: 87.23
      blind: false
      sGroup: 3
    - lines_out:
      - L611
      sources_out:
      - S1
      min_fault_a: 402.89
      floor_a: 74.91
      blind: false
      sGroup: 3
    - lines_out:
      - L49
      sources_out: []
      min_fault_a: 401.28
      floor_a: 102.43
      blind: false
      sGroup: 3
    - lines_out:
      - L49
      sources_out:
      - S1
      min_fault_a: 398.2
      floor_a: 63.17
      blind: false
      sGroup: 3
    - lines_out:
      - L34
      sources_out:
      - S2
      min_fault_a: 388.39
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L34
      sources_out:
      - S8
      min_fault_a: 377.53
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L47
      sources_out: []
      min_fault_a: 377.02
      floor_a: 97.28
      blind: false
      sGroup: 4
    - lines_out:
      - L23
      sources_out: []
      min_fault_a: 375.42
      floor_a: 77.26
      blind: false
      sGroup: 4
    - lines_out:
      - L47
      sources_out:
      - S1
      min_fault_a: 374.26
      floor_a: 59.65
      blind: false
      sGroup: 4
    - lines_out:
      - L23
      sources_out:
      - S1
      min_fault_a: 373.58
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L45
      sources_out:
      - S2
      min_fault_a: 368.69
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L56
      sources_out: []
      min_fault_a: 365.72
      floor_a: 100.5
      blind: false
      sGroup: 4
    - lines_out:
      - L56
      sources_out:
      - S1
      min_fault_a: 361.33
      floor_a: 99.1
      blind: false
      sGroup: 4
    - lines_out:
      - L45
      sources_out:
      - S8
      min_fault_a: 355.79
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L79
      sources_out:
      - S2
      min_fault_a: 355.22
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L78
      sources_out:
      - S1
      min_fault_a: 352.86
      floor_a: 63.19
      blind: false
      sGroup: 4
    - lines_out: []
      sources_out:
      - S2
      min_fault_a: 350.84
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L1213
      sources_out:
      - S2
      min_fault_a: 350.26
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L910
      sources_out:
      - S2
      min_fault_a: 350.16
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L914
      sources_out:
      - S2
      min_fault_a: 349.81
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L79
      sources_out:
      - S8
      min_fault_a: 349.64
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L612
      sources_out:
      - S2
      min_fault_a: 348.87
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L1011
      sources_out:
      - S2
      min_fault_a: 348.56
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L613
      sources_out:
      - S2
      min_fault_a: 348.17
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L1314
      sources_out:
      - S2
      min_fault_a: 348.1
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L78
      sources_out: []
      min_fault_a: 347.78
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L78
      sources_out:
      - S8
      min_fault_a: 347.78
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out: []
      sources_out:
      - S8
      min_fault_a: 347.78
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L1213
      sources_out:
      - S8
      min_fault_a: 347.55
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L25
      sources_out:
      - S8
      min_fault_a: 346.49
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L612
      sources_out:
      - S8
      min_fault_a: 346.37
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L910
      sources_out:
      - S8
      min_fault_a: 345.93
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L613
      sources_out:
      - S8
      min_fault_a: 345.86
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L914
      sources_out:
      - S8
      min_fault_a: 345.48
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L1011
      sources_out:
      - S8
      min_fault_a: 345.18
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L1314
      sources_out:
      - S8
      min_fault_a: 344.58
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L611
      sources_out:
      - S2
      min_fault_a: 343.05
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L25
      sources_out:
      - S2
      min_fault_a: 342.98
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L611
      sources_out:
      - S8
      min_fault_a: 341.03
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L24
      sources_out: []
      min_fault_a: 340.78
      floor_a: 118.69
      blind: false
      sGroup: 4
    - lines_out:
      - L49
      sources_out:
      - S8
      min_fault_a: 340.1
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L49
      sources_out:
      - S2
      min_fault_a: 338.8
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L24
      sources_out:
      - S1
      min_fault_a: 338.18
      floor_a: 80.4
      blind: false
      sGroup: 4
    - lines_out:
      - L23
      sources_out:
      - S2
      min_fault_a: 336.44
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L47
      sources_out:
      - S8
      min_fault_a: 325.4
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L15
      sources_out:
      - S6
      min_fault_a: 320.75
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L15
      sources_out:
      - S3
      min_fault_a: 319.87
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L47
      sources_out:
      - S2
      min_fault_a: 309.99
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L56
      sources_out:
      - S2
      min_fault_a: 308.68
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L23
      sources_out:
      - S8
      min_fault_a: 304.22
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L56
      sources_out:
      - S8
      min_fault_a: 299.65
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L24
      sources_out:
      - S2
      min_fault_a: 290.86
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L24
      sources_out:
      - S8
      min_fault_a: 289.34
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L34
      sources_out:
      - S6
      min_fault_a: 286.22
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L78
      sources_out:
      - S2
      min_fault_a: 280.28
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L25
      sources_out:
      - S6
      min_fault_a: 272.4
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L79
      sources_out:
      - S6
      min_fault_a: 267.26
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L45
      sources_out:
      - S6
      min_fault_a: 263.73
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L914
      sources_out:
      - S6
      min_fault_a: 261.85
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L910
      sources_out:
      - S6
      min_fault_a: 261.56
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L1314
      sources_out:
      - S6
      min_fault_a: 259.51
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L1011
      sources_out:
      - S6
      min_fault_a: 258.57
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L45
      sources_out:
      - S3
      min_fault_a: 256.68
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L1213
      sources_out:
      - S6
      min_fault_a: 256.58
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out: []
      sources_out:
      - S6
      min_fault_a: 256.45
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L613
      sources_out:
      - S6
      min_fault_a: 255.23
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L612
      sources_out:
      - S6
      min_fault_a: 254.74
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L49
      sources_out:
      - S6
      min_fault_a: 251.48
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L611
      sources_out:
      - S6
      min_fault_a: 251.31
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L79
      sources_out:
      - S3
      min_fault_a: 250.21
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out: []
      sources_out:
      - S3
      min_fault_a: 244.57
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L1213
      sources_out:
      - S3
      min_fault_a: 244.34
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L1011
      sources_out:
      - S3
      min_fault_a: 242.71
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L612
      sources_out:
      - S3
      min_fault_a: 242.64
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L613
      sources_out:
      - S3
      min_fault_a: 242.22
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L1314
      sources_out:
      - S3
      min_fault_a: 242.12
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L910
      sources_out:
      - S3
      min_fault_a: 238.68
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L914
      sources_out:
      - S3
      min_fault_a: 238.49
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L611
      sources_out:
      - S3
      min_fault_a: 238.29
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L47
      sources_out:
      - S6
      min_fault_a: 230.56
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L34
      sources_out:
      - S3
      min_fault_a: 229.66
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L49
      sources_out:
      - S3
      min_fault_a: 227.52
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L23
      sources_out:
      - S3
      min_fault_a: 226.63
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L25
      sources_out:
      - S3
      min_fault_a: 217.21
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L47
      sources_out:
      - S3
      min_fault_a: 210.93
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L56
      sources_out:
      - S6
      min_fault_a: 210.74
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L24
      sources_out:
      - S6
      min_fault_a: 207.97
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L23
      sources_out:
      - S6
      min_fault_a: 207.29
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L24
      sources_out:
      - S3
      min_fault_a: 196.27
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L78
      sources_out:
      - S6
      min_fault_a: 192.15
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L56
      sources_out:
      - S3
      min_fault_a: 190.14
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L78
      sources_out:
      - S3
      min_fault_a: 181.72
      floor_a: 50.0
      blind: false
      sGroup: 7
  R23:
    relay: R23
    width_a: 80.0
    groups:
    - sGroup: 1
      lower_a: 732.21
      upper_a: 812.21
      StrVal: 617.57
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 2
      lower_a: 652.21
      upper_a: 732.21
      StrVal: 326.11
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 3
      lower_a: 572.21
      upper_a: 652.21
      StrVal: 571.62
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 4
      lower_a: 492.21
      upper_a: 572.21
      StrVal: 426.55
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 5
      lower_a: 412.21
      upper_a: 492.21
      StrVal: 344.77
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 6
      lower_a: 332.21
      upper_a: 412.21
      StrVal: 166.11
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 7
      lower_a: 252.21
      upper_a: 332.21
      StrVal: 183.1
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 8
      lower_a: 172.21
      upper_a: 252.21
      StrVal: 129.16
      TmMult: 0.025
      curve: standard inverse/IEC
    selection:
    - lines_out:
      - L34
      sources_out:
      - S3
      min_fault_a: 812.21
      floor_a: 617.57
      blind: false
      sGroup: 1
    - lines_out:
      - L24
      sources_out:
      - S3
      min_fault_a: 660.83
      floor_a: 278.96
      blind: false
      sGroup: 2
    - lines_out:
      - L47
      sources_out:
      - S3
      min_fault_a: 628.33
      floor_a: 303.08
      blind: false
      sGroup: 3
    - lines_out:
      - L78
      sources_out:
      - S3
      min_fault_a: 628.24
      floor_a: 204.94
      blind: false
      sGroup: 3
    - lines_out:
      - L45
      sources_out:
      - S3
      min_fault_a: 626.77
      floor_a: 236.54
      blind: false
      sGroup: 3
    - lines_out:
      - L611
      sources_out:
      - S3
      min_fault_a: 623.85
      floor_a: 215.28
      blind: false
      sGroup: 3
    - lines_out:
      - L613
      sources_out:
      - S3
      min_fault_a: 619.56
      floor_a: 213.67
      blind: false
      sGroup: 3
    - lines_out: []
      sources_out:
      - S3
      min_fault_a: 618.99
      floor_a: 305.07
      blind: false
      sGroup: 3
    - lines_out:
      - L612
      sources_out:
      - S3
      min_fault_a: 618.92
      floor_a: 210.79
      blind: false
      sGroup: 3
    - lines_out:
      - L1213
      sources_out:
      - S3
      min_fault_a: 618.1
      floor_a: 215.2
      blind: false
      sGroup: 3
    - lines_out:
      - L1011
      sources_out:
      - S3
      min_fault_a: 617.13
      floor_a: 229.92
      blind: false
      sGroup: 3
    - lines_out:
      - L1314
      sources_out:
      - S3
      min_fault_a: 616.53
      floor_a: 228.25
      blind: false
      sGroup: 3
    - lines_out:
      - L49
      sources_out:
      - S3
      min_fault_a: 614.13
      floor_a: 286.95
      blind: false
      sGroup: 3
    - lines_out:
      - L79
      sources_out:
      - S3
      min_fault_a: 608.76
      floor_a: 275.34
      blind: false
      sGroup: 3
    - lines_out:
      - L914
      sources_out:
      - S3
      min_fault_a: 606.2
      floor_a: 252.22
      blind: false
      sGroup: 3
    - lines_out:
      - L56
      sources_out:
      - S3
      min_fault_a: 606.01
      floor_a: 213.29
      blind: false
      sGroup: 3
    - lines_out:
      - L910
      sources_out:
      - S3
      min_fault_a: 604.35
      floor_a: 252.96
      blind: false
      sGroup: 3
    - lines_out:
      - L34
      sources_out: []
      min_fault_a: 593.13
      floor_a: 571.62
      blind: false
      sGroup: 3
    - lines_out:
      - L25
      sources_out:
      - S3
      min_fault_a: 581.18
      floor_a: 197.88
      blind: false
      sGroup: 3
    - lines_out:
      - L34
      sources_out:
      - S8
      min_fault_a: 580.44
      floor_a: 582.17
      blind: true
      sGroup: 1
    - lines_out:
      - L15
      sources_out:
      - S3
      min_fault_a: 576.48
      floor_a: 199.85
      blind: false
      sGroup: 3
    - lines_out:
      - L34
      sources_out:
      - S6
      min_fault_a: 569.09
      floor_a: 591.4
      blind: true
      sGroup: 1
    - lines_out:
      - L34
      sources_out:
      - S2
      min_fault_a: 561.72
      floor_a: 595.05
      blind: true
      sGroup: 1
    - lines_out:
      - L24
      sources_out:
      - S6
      min_fault_a: 558.53
      floor_a: 408.33
      blind: false
      sGroup: 4
    - lines_out:
      - L24
      sources_out:
      - S2
      min_fault_a: 549.74
      floor_a: 426.55
      blind: false
      sGroup: 4
    - lines_out:
      - L611
      sources_out:
      - S2
      min_fault_a: 548.07
      floor_a: 235.93
      blind: false
      sGroup: 4
    - lines_out:
      - L45
      sources_out:
      - S2
      min_fault_a: 547.43
      floor_a: 307.5
      blind: false
      sGroup: 4
    - lines_out:
      - L1314
      sources_out:
      - S2
      min_fault_a: 543.93
      floor_a: 240.52
      blind: false
      sGroup: 4
    - lines_out:
      - L613
      sources_out:
      - S2
      min_fault_a: 543.64
      floor_a: 232.91
      blind: false
      sGroup: 4
    - lines_out:
      - L1011
      sources_out:
      - S2
      min_fault_a: 543.6
      floor_a: 244.74
      blind: false
      sGroup: 4
    - lines_out:
      - L24
      sources_out:
      - S8
      min_fault_a: 542.72
      floor_a: 420.51
      blind: false
      sGroup: 4
    - lines_out:
      - L612
      sources_out:
      - S2
      min_fault_a: 542.51
      floor_a: 235.23
      blind: false
      sGroup: 4
    - lines_out:
      - L1213
      sources_out:
      - S2
      min_fault_a: 542.08
      floor_a: 234.53
      blind: false
      sGroup: 4
    - lines_out: []
      sources_out:
      - S2
      min_fault_a: 541.93
      floor_a: 302.49
      blind: false
      sGroup: 4
    - lines_out:
      - L914
      sources_out:
      - S2
      min_fault_a: 538.26
      floor_a: 249.5
      blind: false
      sGroup: 4
    - lines_out:
      - L910
      sources_out:
      - S2
      min_fault_a: 537.13
      floor_a: 251.59
      blind: false
      sGroup: 4
    - lines_out:
      - L49
      sources_out:
      - S2
      min_fault_a: 534.68
      floor_a: 307.27
      blind: false
      sGroup: 4
    - lines_out:
      - L56
      sources_out:
      - S2
      min_fault_a: 534.39
      floor_a: 259.97
      blind: false
      sGroup: 4
    - lines_out:
      - L78
      sources_out:
      - S2
      min_fault_a: 532.55
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L24
      sources_out: []
      min_fault_a: 530.66
      floor_a: 413.82
      blind: false
      sGroup: 4
    - lines_out:
      - L47
      sources_out:
      - S2
      min_fault_a: 527.6
      floor_a: 334.75
      blind: false
      sGroup: 4
    - lines_out:
      - L611
      sources_out:
      - S8
      min_fault_a: 516.23
      floor_a: 247.11
      blind: false
      sGroup: 4
    - lines_out:
      - L45
      sources_out:
      - S8
      min_fault_a: 515.28
      floor_a: 296.11
      blind: false
      sGroup: 4
    - lines_out:
      - L1314
      sources_out:
      - S8
      min_fault_a: 510.71
      floor_a: 259.02
      blind: false
      sGroup: 4
    - lines_out:
      - L1011
      sources_out:
      - S8
      min_fault_a: 510.43
      floor_a: 260.24
      blind: false
      sGroup: 4
    - lines_out:
      - L47
      sources_out:
      - S8
      min_fault_a: 510.29
      floor_a: 311.99
      blind: false
      sGroup: 4
    - lines_out:
      - L613
      sources_out:
      - S8
      min_fault_a: 509.83
      floor_a: 245.32
      blind: false
      sGroup: 4
    - lines_out:
      - L78
      sources_out:
      - S6
      min_fault_a: 508.64
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L56
      sources_out:
      - S6
      min_fault_a: 508.54
      floor_a: 293.43
      blind: false
      sGroup: 4
    - lines_out:
      - L47
      sources_out:
      - S6
      min_fault_a: 508.51
      floor_a: 293.54
      blind: false
      sGroup: 4
    - lines_out:
      - L1213
      sources_out:
      - S8
      min_fault_a: 507.92
      floor_a: 243.08
      blind: false
      sGroup: 4
    - lines_out:
      - L612
      sources_out:
      - S8
      min_fault_a: 507.53
      floor_a: 240.62
      blind: false
      sGroup: 4
    - lines_out:
      - L78
      sources_out: []
      min_fault_a: 507.52
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L78
      sources_out:
      - S8
      min_fault_a: 507.52
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out: []
      sources_out:
      - S8
      min_fault_a: 507.52
      floor_a: 325.05
      blind: false
      sGroup: 4
    - lines_out:
      - L79
      sources_out:
      - S2
      min_fault_a: 507.31
      floor_a: 271.2
      blind: false
      sGroup: 4
    - lines_out:
      - L47
      sources_out: []
      min_fault_a: 506.23
      floor_a: 312.5
      blind: false
      sGroup: 4
    - lines_out:
      - L15
      sources_out:
      - S2
      min_fault_a: 504.49
      floor_a: 190.79
      blind: false
      sGroup: 4
    - lines_out:
      - L611
      sources_out: []
      min_fault_a: 503.54
      floor_a: 243.48
      blind: false
      sGroup: 4
    - lines_out:
      - L56
      sources_out:
      - S8
      min_fault_a: 502.08
      floor_a: 287.47
      blind: false
      sGroup: 4
    - lines_out:
      - L45
      sources_out:
      - S6
      min_fault_a: 501.99
      floor_a: 300.67
      blind: false
      sGroup: 4
    - lines_out:
      - L49
      sources_out:
      - S8
      min_fault_a: 501.6
      floor_a: 303.33
      blind: false
      sGroup: 4
    - lines_out:
      - L914
      sources_out:
      - S8
      min_fault_a: 500.97
      floor_a: 282.48
      blind: false
      sGroup: 4
    - lines_out:
      - L613
      sources_out: []
      min_fault_a: 499.89
      floor_a: 241.63
      blind: false
      sGroup: 4
    - lines_out:
      - L910
      sources_out:
      - S8
      min_fault_a: 498.78
      floor_a: 283.34
      blind: false
      sGroup: 4
    - lines_out:
      - L1213
      sources_out: []
      min_fault_a: 498.52
      floor_a: 241.27
      blind: false
      sGroup: 4
    - lines_out:
      - L45
      sources_out: []
      min_fault_a: 498.35
      floor_a: 303.37
      blind: false
      sGroup: 4
    - lines_out: []
      sources_out: []
      min_fault_a: 498.23
      floor_a: 320.02
      blind: false
      sGroup: 4
    - lines_out:
      - L612
      sources_out: []
      min_fault_a: 498.18
      floor_a: 238.23
      blind: false
      sGroup: 4
    - lines_out:
      - L1011
      sources_out: []
      min_fault_a: 495.44
      floor_a: 258.74
      blind: false
      sGroup: 4
    - lines_out:
      - L611
      sources_out:
      - S6
      min_fault_a: 495.13
      floor_a: 240.55
      blind: false
      sGroup: 4
    - lines_out:
      - L49
      sources_out: []
      min_fault_a: 494.76
      floor_a: 302.04
      blind: false
      sGroup: 4
    - lines_out:
      - L1314
      sources_out: []
      min_fault_a: 494.62
      floor_a: 257.33
      blind: false
      sGroup: 4
    - lines_out:
      - L25
      sources_out:
      - S2
      min_fault_a: 494.16
      floor_a: 316.92
      blind: false
      sGroup: 4
    - lines_out:
      - L613
      sources_out:
      - S6
      min_fault_a: 494.06
      floor_a: 238.13
      blind: false
      sGroup: 4
    - lines_out:
      - L79
      sources_out:
      - S8
      min_fault_a: 493.65
      floor_a: 294.53
      blind: false
      sGroup: 4
    - lines_out: []
      sources_out:
      - S6
      min_fault_a: 493.18
      floor_a: 326.64
      blind: false
      sGroup: 4
    - lines_out:
      - L1213
      sources_out:
      - S6
      min_fault_a: 493.15
      floor_a: 239.81
      blind: false
      sGroup: 4
    - lines_out:
      - L612
      sources_out:
      - S6
      min_fault_a: 492.04
      floor_a: 245.93
      blind: false
      sGroup: 5
    - lines_out:
      - L1011
      sources_out:
      - S6
      min_fault_a: 491.63
      floor_a: 258.02
      blind: false
      sGroup: 5
    - lines_out:
      - L1314
      sources_out:
      - S6
      min_fault_a: 491.58
      floor_a: 254.62
      blind: false
      sGroup: 5
    - lines_out:
      - L79
      sources_out:
      - S6
      min_fault_a: 487.18
      floor_a: 282.94
      blind: false
      sGroup: 5
    - lines_out:
      - L79
      sources_out: []
      min_fault_a: 487.1
      floor_a: 294.48
      blind: false
      sGroup: 5
    - lines_out:
      - L49
      sources_out:
      - S6
      min_fault_a: 485.85
      floor_a: 296.36
      blind: false
      sGroup: 5
    - lines_out:
      - L914
      sources_out: []
      min_fault_a: 484.23
      floor_a: 277.03
      blind: false
      sGroup: 5
    - lines_out:
      - L914
      sources_out:
      - S6
      min_fault_a: 483.26
      floor_a: 269.86
      blind: false
      sGroup: 5
    - lines_out:
      - L910
      sources_out: []
      min_fault_a: 482.62
      floor_a: 278.56
      blind: false
      sGroup: 5
    - lines_out:
      - L910
      sources_out:
      - S6
      min_fault_a: 482.39
      floor_a: 271.58
      blind: false
      sGroup: 5
    - lines_out:
      - L56
      sources_out: []
      min_fault_a: 482.27
      floor_a: 303.34
      blind: false
      sGroup: 5
    - lines_out:
      - L25
      sources_out: []
      min_fault_a: 475.8
      floor_a: 341.46
      blind: false
      sGroup: 5
    - lines_out:
      - L25
      sources_out:
      - S8
      min_fault_a: 468.2
      floor_a: 344.77
      blind: false
      sGroup: 5
    - lines_out:
      - L25
      sources_out:
      - S6
      min_fault_a: 467.09
      floor_a: 342.28
      blind: false
      sGroup: 5
    - lines_out:
      - L15
      sources_out:
      - S8
      min_fault_a: 464.54
      floor_a: 190.67
      blind: false
      sGroup: 5
    - lines_out:
      - L15
      sources_out:
      - S6
      min_fault_a: 453.56
      floor_a: 196.56
      blind: false
      sGroup: 5
    - lines_out:
      - L15
      sources_out: []
      min_fault_a: 453.49
      floor_a: 190.93
      blind: false
      sGroup: 5
    - lines_out:
      - L12
      sources_out:
      - S3
      min_fault_a: 391.93
      floor_a: 144.57
      blind: false
      sGroup: 6
    - lines_out:
      - L12
      sources_out:
      - S2
      min_fault_a: 357.73
      floor_a: 143.89
      blind: false
      sGroup: 6
    - lines_out:
      - L34
      sources_out:
      - S1
      min_fault_a: 352.87
      floor_a: 123.05
      blind: false
      sGroup: 6
    - lines_out:
      - L12
      sources_out: []
      min_fault_a: 298.1
      floor_a: 183.1
      blind: false
      sGroup: 7
    - lines_out:
      - L12
      sources_out:
      - S8
      min_fault_a: 294.01
      floor_a: 168.53
      blind: false
      sGroup: 7
    - lines_out:
      - L12
      sources_out:
      - S6
      min_fault_a: 260.87
      floor_a: 136.91
      blind: false
      sGroup: 7
    - lines_out:
      - L611
      sources_out:
      - S1
      min_fault_a: 248.96
      floor_a: 50.0
      blind: false
      sGroup: 8
    - lines_out:
      - L45
      sources_out:
      - S1
      min_fault_a: 246.5
      floor_a: 54.1
      blind: false
      sGroup: 8
    - lines_out:
      - L1314
      sources_out:
      - S1
      min_fault_a: 245.31
      floor_a: 50.0
      blind: false
      sGroup: 8
    - lines_out:
      - L1011
      sources_out:
      - S1
      min_fault_a: 243.87
      floor_a: 50.0
      blind: false
      sGroup: 8
    - lines_out:
      - L24
      sources_out:
      - S1
      min_fault_a: 242.08
      floor_a: 102.85
      blind: false
      sGroup: 8
    - lines_out:
      - L613
      sources_out:
      - S1
      min_fault_a: 241.89
      floor_a: 50.0
      blind: false
      sGroup: 8
    - lines_out:
      - L1213
      sources_out:
      - S1
      min_fault_a: 241.09
      floor_a: 50.0
      blind: false
      sGroup: 8
    - lines_out:
      - L79
      sources_out:
      - S1
      min_fault_a: 240.2
      floor_a: 50.0
      blind: false
      sGroup: 8
    - lines_out: []
      sources_out:
      - S1
      min_fault_a: 239.92
      floor_a: 50.0
      blind: false
      sGroup: 8
    - lines_out:
      - L612
      sources_out:
      - S1
      min_fault_a: 239.05
      floor_a: 50.0
      blind: false
      sGroup: 8
    - lines_out:
      - L914
      sources_out:
      - S1
      min_fault_a: 232.65
      floor_a: 50.0
      blind: false
      sGroup: 8
    - lines_out:
      - L910
      sources_out:
      - S1
      min_fault_a: 230.41
      floor_a: 50.0
      blind: false
      sGroup: 8
    - lines_out:
      - L47
      sources_out:
      - S1
      min_fault_a: 226.18
      floor_a: 50.0
      blind: false
      sGroup: 8
    - lines_out:
      - L49
      sources_out:
      - S1
      min_fault_a: 225.85
      floor_a: 50.0
      blind: false
      sGroup: 8
    - lines_out:
      - L12
      sources_out:
      - S1
      min_fault_a: 224.83
      floor_a: 129.16
      blind: false
      sGroup: 8
    - lines_out:
      - L15
      sources_out:
      - S1
      min_fault_a: 224.8
      floor_a: 86.04
      blind: false
      sGroup: 8
    - lines_out:
      - L25
      sources_out:
      - S1
      min_fault_a: 214.09
      floor_a: 118.84
      blind: false
      sGroup: 8
    - lines_out:
      - L56
      sources_out:
      - S1
      min_fault_a: 207.59
      floor_a: 50.0
      blind: false
      sGroup: 8
    - lines_out:
      - L78
      sources_out:
      - S1
      min_fault_a: 189.59
      floor_a: 50.0
      blind: false
      sGroup: 8
  R24:
    relay: R24
    width_a: 60.0
    groups:
    - sGroup: 1
      lower_a: 582.58
      upper_a: 642.58
      StrVal: 403.68
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 2
      lower_a: 522.58
      upper_a: 582.58
      StrVal: 430.04
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 3
      lower_a: 462.58
      upper_a: 522.58
      StrVal: 461.18
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 4
      lower_a: 402.58
      upper_a: 462.58
      StrVal: 401.26
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 5
      lower_a: 342.58
      upper_a: 402.58
      StrVal: 219.87
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 6
      lower_a: 282.58
      upper_a: 342.58
      StrVal: 183.0
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 7
      lower_a: 222.58
      upper_a: 282.58
      StrVal: 189.59
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 8
      lower_a: 237.97
      upper_a: 297.97
      StrVal: 237.97
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 9
      lower_a: 506.96
      upper_a: 566.96
      StrVal: 506.96
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 10
      lower_a: 530.0
      upper_a: 590.0
      StrVal: 530.0
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 11
      lower_a: 545.85
      upper_a: 605.85
      StrVal: 545.85
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 12
      lower_a: 594.19
      upper_a: 654.19
      StrVal: 594.19
      TmMult: 0.025
      curve: standard inverse/IEC
    selection:
    - lines_out:
      - L34
      sources_out:
      - S6
      min_fault_a: 642.58
      floor_a: 398.28
      blind: false
      sGroup: 1
    - lines_out:
      - L34
      sources_out:
      - S8
      min_fault_a: 614.41
      floor_a: 400.51
      blind: false
      sGroup: 1
    - lines_out:
      - L34
      sources_out:
      - S2
      min_fault_a: 608.83
      floor_a: 403.68
      blind: false
      sGroup: 1
    - lines_out:
      - L34
      sources_out: []
      min_fault_a: 575.83
      floor_a: 395.39
      blind: false
      sGroup: 2
    - lines_out:
      - L23
      sources_out:
      - S3
      min_fault_a: 561.54
      floor_a: 369.38
      blind: false
      sGroup: 2
    - lines_out:
      - L45
      sources_out:
      - S6
      min_fault_a: 560.12
      floor_a: 412.59
      blind: false
      sGroup: 2
    - lines_out:
      - L56
      sources_out:
      - S6
      min_fault_a: 543.71
      floor_a: 310.3
      blind: false
      sGroup: 2
    - lines_out:
      - L23
      sources_out:
      - S6
      min_fault_a: 539.59
      floor_a: 397.0
      blind: false
      sGroup: 2
    - lines_out:
      - L45
      sources_out:
      - S8
      min_fault_a: 535.59
      floor_a: 430.04
      blind: false
      sGroup: 2
    - lines_out:
      - L78
      sources_out:
      - S6
      min_fault_a: 531.71
      floor_a: 301.94
      blind: false
      sGroup: 2
    - lines_out:
      - L45
      sources_out:
      - S3
      min_fault_a: 529.6
      floor_a: 424.57
      blind: false
      sGroup: 2
    - lines_out:
      - L34
      sources_out:
      - S3
      min_fault_a: 515.38
      floor_a: 408.42
      blind: false
      sGroup: 3
    - lines_out:
      - L23
      sources_out:
      - S8
      min_fault_a: 510.55
      floor_a: 411.81
      blind: false
      sGroup: 3
    - lines_out:
      - L611
      sources_out:
      - S6
      min_fault_a: 506.73
      floor_a: 409.67
      blind: false
      sGroup: 3
    - lines_out:
      - L47
      sources_out:
      - S6
      min_fault_a: 506.53
      floor_a: 585.2
      blind: true
      sGroup: 12
    - lines_out:
      - L45
      sources_out:
      - S2
      min_fault_a: 506.18
      floor_a: 417.18
      blind: false
      sGroup: 3
    - lines_out:
      - L25
      sources_out:
      - S6
      min_fault_a: 505.83
      floor_a: 304.71
      blind: false
      sGroup: 3
    - lines_out:
      - L613
      sources_out:
      - S6
      min_fault_a: 502.76
      floor_a: 405.99
      blind: false
      sGroup: 3
    - lines_out:
      - L1314
      sources_out:
      - S6
      min_fault_a: 502.4
      floor_a: 434.48
      blind: false
      sGroup: 3
    - lines_out:
      - L1011
      sources_out:
      - S6
      min_fault_a: 502.14
      floor_a: 434.9
      blind: false
      sGroup: 3
    - lines_out:
      - L612
      sources_out:
      - S6
      min_fault_a: 501.91
      floor_a: 391.23
      blind: false
      sGroup: 3
    - lines_out:
      - L1213
      sources_out:
      - S6
      min_fault_a: 500.9
      floor_a: 402.33
      blind: false
      sGroup: 3
    - lines_out: []
      sources_out:
      - S6
      min_fault_a: 500.79
      floor_a: 529.8
      blind: true
      sGroup: 10
    - lines_out:
      - L914
      sources_out:
      - S6
      min_fault_a: 498.25
      floor_a: 486.13
      blind: true
      sGroup: 9
    - lines_out:
      - L910
      sources_out:
      - S6
      min_fault_a: 497.62
      floor_a: 486.23
      blind: true
      sGroup: 9
    - lines_out:
      - L49
      sources_out:
      - S6
      min_fault_a: 497.38
      floor_a: 543.69
      blind: true
      sGroup: 11
    - lines_out:
      - L45
      sources_out: []
      min_fault_a: 495.68
      floor_a: 428.28
      blind: false
      sGroup: 3
    - lines_out:
      - L79
      sources_out:
      - S6
      min_fault_a: 491.48
      floor_a: 530.0
      blind: true
      sGroup: 10
    - lines_out:
      - L611
      sources_out:
      - S8
      min_fault_a: 491.2
      floor_a: 400.93
      blind: false
      sGroup: 3
    - lines_out:
      - L23
      sources_out:
      - S2
      min_fault_a: 490.23
      floor_a: 411.02
      blind: false
      sGroup: 3
    - lines_out:
      - L78
      sources_out:
      - S3
      min_fault_a: 488.0
      floor_a: 215.66
      blind: false
      sGroup: 3
    - lines_out:
      - L1314
      sources_out:
      - S8
      min_fault_a: 487.3
      floor_a: 412.37
      blind: false
      sGroup: 3
    - lines_out:
      - L15
      sources_out:
      - S6
      min_fault_a: 485.83
      floor_a: 310.41
      blind: false
      sGroup: 3
    - lines_out:
      - L1011
      sources_out:
      - S8
      min_fault_a: 485.44
      floor_a: 411.27
      blind: false
      sGroup: 3
    - lines_out:
      - L56
      sources_out:
      - S8
      min_fault_a: 483.87
      floor_a: 334.98
      blind: false
      sGroup: 3
    - lines_out:
      - L613
      sources_out:
      - S8
      min_fault_a: 481.06
      floor_a: 396.27
      blind: false
      sGroup: 3
    - lines_out:
      - L78
      sources_out:
      - S2
      min_fault_a: 480.55
      floor_a: 114.42
      blind: false
      sGroup: 3
    - lines_out:
      - L914
      sources_out:
      - S8
      min_fault_a: 480.37
      floor_a: 461.18
      blind: false
      sGroup: 3
    - lines_out:
      - L612
      sources_out:
      - S8
      min_fault_a: 478.42
      floor_a: 387.73
      blind: false
      sGroup: 3
    - lines_out:
      - L47
      sources_out:
      - S8
      min_fault_a: 477.54
      floor_a: 587.85
      blind: true
      sGroup: 12
    - lines_out:
      - L910
      sources_out:
      - S8
      min_fault_a: 477.32
      floor_a: 460.85
      blind: false
      sGroup: 3
    - lines_out:
      - L1213
      sources_out:
      - S8
      min_fault_a: 477.31
      floor_a: 388.93
      blind: false
      sGroup: 3
    - lines_out:
      - L78
      sources_out: []
      min_fault_a: 476.54
      floor_a: 164.17
      blind: false
      sGroup: 3
    - lines_out:
      - L78
      sources_out:
      - S8
      min_fault_a: 476.54
      floor_a: 164.17
      blind: false
      sGroup: 3
    - lines_out: []
      sources_out:
      - S8
      min_fault_a: 476.54
      floor_a: 515.66
      blind: true
      sGroup: 10
    - lines_out:
      - L49
      sources_out:
      - S8
      min_fault_a: 476.45
      floor_a: 527.1
      blind: true
      sGroup: 10
    - lines_out:
      - L23
      sources_out: []
      min_fault_a: 473.65
      floor_a: 424.35
      blind: false
      sGroup: 3
    - lines_out:
      - L79
      sources_out:
      - S8
      min_fault_a: 473.01
      floor_a: 518.1
      blind: true
      sGroup: 10
    - lines_out:
      - L611
      sources_out:
      - S3
      min_fault_a: 473.0
      floor_a: 393.77
      blind: false
      sGroup: 3
    - lines_out:
      - L1314
      sources_out:
      - S3
      min_fault_a: 470.04
      floor_a: 413.14
      blind: false
      sGroup: 3
    - lines_out:
      - L47
      sources_out:
      - S3
      min_fault_a: 469.39
      floor_a: 594.19
      blind: true
      sGroup: 12
    - lines_out:
      - L25
      sources_out:
      - S8
      min_fault_a: 467.75
      floor_a: 303.05
      blind: false
      sGroup: 3
    - lines_out:
      - L1011
      sources_out:
      - S3
      min_fault_a: 467.59
      floor_a: 412.67
      blind: false
      sGroup: 3
    - lines_out:
      - L611
      sources_out:
      - S2
      min_fault_a: 465.71
      floor_a: 394.65
      blind: false
      sGroup: 3
    - lines_out:
      - L56
      sources_out:
      - S3
      min_fault_a: 463.01
      floor_a: 320.81
      blind: false
      sGroup: 3
    - lines_out:
      - L613
      sources_out:
      - S3
      min_fault_a: 462.64
      floor_a: 388.81
      blind: false
      sGroup: 3
    - lines_out:
      - L914
      sources_out:
      - S3
      min_fault_a: 462.63
      floor_a: 475.66
      blind: true
      sGroup: 9
    - lines_out:
      - L1314
      sources_out:
      - S2
      min_fault_a: 462.14
      floor_a: 410.08
      blind: true
      sGroup: 2
    - lines_out:
      - L47
      sources_out:
      - S2
      min_fault_a: 461.44
      floor_a: 578.49
      blind: true
      sGroup: 12
    - lines_out:
      - L49
      sources_out:
      - S3
      min_fault_a: 461.12
      floor_a: 545.85
      blind: true
      sGroup: 11
    - lines_out:
      - L611
      sources_out: []
      min_fault_a: 460.76
      floor_a: 394.25
      blind: false
      sGroup: 4
    - lines_out:
      - L1011
      sources_out:
      - S2
      min_fault_a: 460.11
      floor_a: 410.47
      blind: true
      sGroup: 2
    - lines_out:
      - L612
      sources_out:
      - S3
      min_fault_a: 459.43
      floor_a: 378.07
      blind: false
      sGroup: 4
    - lines_out:
      - L910
      sources_out:
      - S3
      min_fault_a: 459.26
      floor_a: 476.06
      blind: true
      sGroup: 9
    - lines_out:
      - L1213
      sources_out:
      - S3
      min_fault_a: 458.67
      floor_a: 382.04
      blind: false
      sGroup: 4
    - lines_out: []
      sources_out:
      - S3
      min_fault_a: 457.75
      floor_a: 525.42
      blind: true
      sGroup: 10
    - lines_out:
      - L1314
      sources_out: []
      min_fault_a: 456.58
      floor_a: 402.6
      blind: true
      sGroup: 1
    - lines_out:
      - L613
      sources_out:
      - S2
      min_fault_a: 456.14
      floor_a: 390.31
      blind: false
      sGroup: 4
    - lines_out:
      - L47
      sources_out: []
      min_fault_a: 455.86
      floor_a: 574.81
      blind: true
      sGroup: 12
    - lines_out:
      - L914
      sources_out:
      - S2
      min_fault_a: 455.19
      floor_a: 453.38
      blind: true
      sGroup: 3
    - lines_out:
      - L1011
      sources_out: []
      min_fault_a: 454.67
      floor_a: 401.26
      blind: false
      sGroup: 4
    - lines_out:
      - L56
      sources_out:
      - S2
      min_fault_a: 454.41
      floor_a: 342.5
      blind: false
      sGroup: 4
    - lines_out:
      - L49
      sources_out:
      - S2
      min_fault_a: 453.77
      floor_a: 519.92
      blind: true
      sGroup: 10
    - lines_out:
      - L612
      sources_out:
      - S2
      min_fault_a: 453.22
      floor_a: 381.75
      blind: false
      sGroup: 4
    - lines_out:
      - L1213
      sources_out:
      - S2
      min_fault_a: 452.16
      floor_a: 385.32
      blind: false
      sGroup: 4
    - lines_out:
      - L910
      sources_out:
      - S2
      min_fault_a: 451.92
      floor_a: 453.07
      blind: true
      sGroup: 3
    - lines_out:
      - L79
      sources_out:
      - S3
      min_fault_a: 451.89
      floor_a: 525.86
      blind: true
      sGroup: 10
    - lines_out:
      - L613
      sources_out: []
      min_fault_a: 451.48
      floor_a: 388.55
      blind: false
      sGroup: 4
    - lines_out: []
      sources_out:
      - S2
      min_fault_a: 451.36
      floor_a: 505.01
      blind: true
      sGroup: 9
    - lines_out:
      - L914
      sources_out: []
      min_fault_a: 449.62
      floor_a: 452.57
      blind: true
      sGroup: 3
    - lines_out:
      - L56
      sources_out: []
      min_fault_a: 449.27
      floor_a: 345.94
      blind: false
      sGroup: 4
    - lines_out:
      - L612
      sources_out: []
      min_fault_a: 448.87
      floor_a: 380.29
      blind: false
      sGroup: 4
    - lines_out:
      - L49
      sources_out: []
      min_fault_a: 448.22
      floor_a: 512.25
      blind: true
      sGroup: 10
    - lines_out:
      - L1213
      sources_out: []
      min_fault_a: 447.96
      floor_a: 377.78
      blind: false
      sGroup: 4
    - lines_out: []
      sources_out: []
      min_fault_a: 447.28
      floor_a: 498.8
      blind: true
      sGroup: 9
    - lines_out:
      - L25
      sources_out:
      - S2
      min_fault_a: 446.92
      floor_a: 241.56
      blind: false
      sGroup: 4
    - lines_out:
      - L910
      sources_out: []
      min_fault_a: 446.81
      floor_a: 452.26
      blind: true
      sGroup: 3
    - lines_out:
      - L15
      sources_out:
      - S8
      min_fault_a: 446.22
      floor_a: 290.85
      blind: false
      sGroup: 4
    - lines_out:
      - L79
      sources_out:
      - S2
      min_fault_a: 445.08
      floor_a: 506.96
      blind: true
      sGroup: 9
    - lines_out:
      - L79
      sources_out: []
      min_fault_a: 439.77
      floor_a: 502.63
      blind: true
      sGroup: 9
    - lines_out:
      - L25
      sources_out: []
      min_fault_a: 437.11
      floor_a: 295.16
      blind: false
      sGroup: 4
    - lines_out:
      - L15
      sources_out:
      - S3
      min_fault_a: 429.05
      floor_a: 295.79
      blind: false
      sGroup: 4
    - lines_out:
      - L15
      sources_out:
      - S2
      min_fault_a: 425.82
      floor_a: 283.25
      blind: false
      sGroup: 4
    - lines_out:
      - L25
      sources_out:
      - S3
      min_fault_a: 424.04
      floor_a: 304.16
      blind: false
      sGroup: 4
    - lines_out:
      - L15
      sources_out: []
      min_fault_a: 408.51
      floor_a: 290.84
      blind: false
      sGroup: 4
    - lines_out:
      - L34
      sources_out:
      - S1
      min_fault_a: 348.72
      floor_a: 219.87
      blind: false
      sGroup: 5
    - lines_out:
      - L45
      sources_out:
      - S1
      min_fault_a: 332.68
      floor_a: 100.55
      blind: false
      sGroup: 6
    - lines_out:
      - L25
      sources_out:
      - S1
      min_fault_a: 318.76
      floor_a: 152.67
      blind: false
      sGroup: 6
    - lines_out:
      - L12
      sources_out:
      - S6
      min_fault_a: 313.63
      floor_a: 183.0
      blind: false
      sGroup: 6
    - lines_out:
      - L12
      sources_out:
      - S8
      min_fault_a: 310.19
      floor_a: 162.4
      blind: false
      sGroup: 6
    - lines_out:
      - L12
      sources_out: []
      min_fault_a: 297.2
      floor_a: 121.79
      blind: false
      sGroup: 6
    - lines_out:
      - L15
      sources_out:
      - S1
      min_fault_a: 295.85
      floor_a: 122.66
      blind: false
      sGroup: 6
    - lines_out:
      - L12
      sources_out:
      - S1
      min_fault_a: 295.83
      floor_a: 122.66
      blind: false
      sGroup: 6
    - lines_out:
      - L611
      sources_out:
      - S1
      min_fault_a: 293.11
      floor_a: 130.42
      blind: false
      sGroup: 6
    - lines_out:
      - L1314
      sources_out:
      - S1
      min_fault_a: 285.56
      floor_a: 117.07
      blind: false
      sGroup: 6
    - lines_out:
      - L1011
      sources_out:
      - S1
      min_fault_a: 284.78
      floor_a: 120.77
      blind: false
      sGroup: 6
    - lines_out:
      - L613
      sources_out:
      - S1
      min_fault_a: 284.77
      floor_a: 113.31
      blind: false
      sGroup: 6
    - lines_out:
      - L612
      sources_out:
      - S1
      min_fault_a: 283.03
      floor_a: 109.67
      blind: false
      sGroup: 6
    - lines_out:
      - L1213
      sources_out:
      - S1
      min_fault_a: 281.42
      floor_a: 106.52
      blind: false
      sGroup: 7
    - lines_out:
      - L47
      sources_out:
      - S1
      min_fault_a: 281.16
      floor_a: 188.1
      blind: false
      sGroup: 7
    - lines_out: []
      sources_out:
      - S1
      min_fault_a: 281.12
      floor_a: 237.97
      blind: true
      sGroup: 8
    - lines_out:
      - L78
      sources_out:
      - S1
      min_fault_a: 278.7
      floor_a: 144.28
      blind: false
      sGroup: 7
    - lines_out:
      - L914
      sources_out:
      - S1
      min_fault_a: 278.1
      floor_a: 159.28
      blind: false
      sGroup: 7
    - lines_out:
      - L49
      sources_out:
      - S1
      min_fault_a: 277.67
      floor_a: 189.59
      blind: false
      sGroup: 7
    - lines_out:
      - L910
      sources_out:
      - S1
      min_fault_a: 276.64
      floor_a: 160.1
      blind: false
      sGroup: 7
    - lines_out:
      - L56
      sources_out:
      - S1
      min_fault_a: 272.62
      floor_a: 102.68
      blind: false
      sGroup: 7
    - lines_out:
      - L79
      sources_out:
      - S1
      min_fault_a: 270.96
      floor_a: 181.58
      blind: false
      sGroup: 7
    - lines_out:
      - L23
      sources_out:
      - S1
      min_fault_a: 250.32
      floor_a: 61.9
      blind: false
      sGroup: 7
    - lines_out:
      - L12
      sources_out:
      - S3
      min_fault_a: 250.03
      floor_a: 95.67
      blind: false
      sGroup: 7
    - lines_out:
      - L12
      sources_out:
      - S2
      min_fault_a: 240.02
      floor_a: 50.0
      blind: false
      sGroup: 7
  R25:
    relay: R25
    width_a: 60.0
    groups:
    - sGroup: 1
      lower_a: 587.56
      upper_a: 647.56
      StrVal: 379.31
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 2
      lower_a: 527.56
      upper_a: 587.56
      StrVal: 283.14
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 3
      lower_a: 467.56
      upper_a: 527.56
      StrVal: 340.28
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 4
      lower_a: 407.56
      upper_a: 467.56
      StrVal: 286.08
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 5
      lower_a: 287.56
      upper_a: 347.56
      StrVal: 175.14
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 6
      lower_a: 227.56
      upper_a: 287.56
      StrVal: 202.45
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 7
      lower_a: 167.56
      upper_a: 227.56
      StrVal: 83.78
      TmMult: 0.025
      curve: standard inverse/IEC
    selection:
    - lines_out:
      - L45
      sources_out: []
      min_fault_a: 647.56
      floor_a: 206.4
      blind: false
      sGroup: 1
    - lines_out:
      - L45
      sources_out:
      - S6
      min_fault_a: 637.35
      floor_a: 206.72
      blind: false
      sGroup: 1
    - lines_out:
      - L45
      sources_out:
      - S8
      min_fault_a: 616.87
      floor_a: 210.84
      blind: false
      sGroup: 1
    - lines_out:
      - L45
      sources_out:
      - S2
      min_fault_a: 594.05
      floor_a: 203.59
      blind: false
      sGroup: 1
    - lines_out:
      - L15
      sources_out:
      - S6
      min_fault_a: 588.22
      floor_a: 379.31
      blind: false
      sGroup: 1
    - lines_out:
      - L24
      sources_out:
      - S6
      min_fault_a: 560.43
      floor_a: 283.14
      blind: false
      sGroup: 2
    - lines_out:
      - L34
      sources_out:
      - S6
      min_fault_a: 549.17
      floor_a: 270.26
      blind: false
      sGroup: 2
    - lines_out:
      - L45
      sources_out:
      - S3
      min_fault_a: 541.98
      floor_a: 218.18
      blind: false
      sGroup: 2
    - lines_out:
      - L34
      sources_out:
      - S2
      min_fault_a: 534.67
      floor_a: 81.7
      blind: false
      sGroup: 2
    - lines_out:
      - L15
      sources_out:
      - S2
      min_fault_a: 526.88
      floor_a: 282.43
      blind: false
      sGroup: 3
    - lines_out:
      - L34
      sources_out: []
      min_fault_a: 526.21
      floor_a: 175.84
      blind: false
      sGroup: 3
    - lines_out:
      - L34
      sources_out:
      - S8
      min_fault_a: 525.7
      floor_a: 191.76
      blind: false
      sGroup: 3
    - lines_out:
      - L24
      sources_out:
      - S8
      min_fault_a: 525.39
      floor_a: 189.26
      blind: false
      sGroup: 3
    - lines_out:
      - L15
      sources_out:
      - S8
      min_fault_a: 521.65
      floor_a: 321.34
      blind: false
      sGroup: 3
    - lines_out:
      - L24
      sources_out: []
      min_fault_a: 515.56
      floor_a: 178.62
      blind: false
      sGroup: 3
    - lines_out:
      - L79
      sources_out:
      - S6
      min_fault_a: 513.84
      floor_a: 227.86
      blind: false
      sGroup: 3
    - lines_out:
      - L56
      sources_out: []
      min_fault_a: 511.2
      floor_a: 283.23
      blind: false
      sGroup: 3
    - lines_out:
      - L56
      sources_out:
      - S2
      min_fault_a: 509.03
      floor_a: 281.07
      blind: false
      sGroup: 3
    - lines_out:
      - L24
      sources_out:
      - S2
      min_fault_a: 506.04
      floor_a: 131.21
      blind: false
      sGroup: 3
    - lines_out:
      - L914
      sources_out:
      - S6
      min_fault_a: 504.33
      floor_a: 215.19
      blind: false
      sGroup: 3
    - lines_out:
      - L15
      sources_out: []
      min_fault_a: 503.91
      floor_a: 340.28
      blind: false
      sGroup: 3
    - lines_out:
      - L15
      sources_out:
      - S3
      min_fault_a: 503.44
      floor_a: 285.24
      blind: false
      sGroup: 3
    - lines_out:
      - L910
      sources_out:
      - S6
      min_fault_a: 503.24
      floor_a: 215.24
      blind: false
      sGroup: 3
    - lines_out:
      - L1314
      sources_out:
      - S6
      min_fault_a: 500.75
      floor_a: 200.84
      blind: false
      sGroup: 3
    - lines_out:
      - L56
      sources_out:
      - S8
      min_fault_a: 500.75
      floor_a: 281.16
      blind: false
      sGroup: 3
    - lines_out:
      - L1011
      sources_out:
      - S6
      min_fault_a: 498.91
      floor_a: 199.6
      blind: false
      sGroup: 3
    - lines_out:
      - L49
      sources_out:
      - S6
      min_fault_a: 493.8
      floor_a: 209.61
      blind: false
      sGroup: 3
    - lines_out:
      - L23
      sources_out:
      - S6
      min_fault_a: 493.78
      floor_a: 178.48
      blind: false
      sGroup: 3
    - lines_out:
      - L1213
      sources_out:
      - S6
      min_fault_a: 493.35
      floor_a: 194.26
      blind: false
      sGroup: 3
    - lines_out: []
      sources_out:
      - S6
      min_fault_a: 492.57
      floor_a: 243.73
      blind: false
      sGroup: 3
    - lines_out:
      - L613
      sources_out:
      - S6
      min_fault_a: 492.17
      floor_a: 190.3
      blind: false
      sGroup: 3
    - lines_out:
      - L612
      sources_out:
      - S6
      min_fault_a: 491.83
      floor_a: 191.13
      blind: false
      sGroup: 3
    - lines_out:
      - L611
      sources_out:
      - S6
      min_fault_a: 491.34
      floor_a: 183.4
      blind: false
      sGroup: 3
    - lines_out:
      - L79
      sources_out: []
      min_fault_a: 488.57
      floor_a: 139.59
      blind: false
      sGroup: 3
    - lines_out:
      - L78
      sources_out:
      - S6
      min_fault_a: 487.31
      floor_a: 200.34
      blind: false
      sGroup: 3
    - lines_out:
      - L47
      sources_out:
      - S6
      min_fault_a: 486.73
      floor_a: 205.78
      blind: false
      sGroup: 3
    - lines_out:
      - L79
      sources_out:
      - S2
      min_fault_a: 484.34
      floor_a: 69.28
      blind: false
      sGroup: 3
    - lines_out:
      - L910
      sources_out: []
      min_fault_a: 482.38
      floor_a: 128.26
      blind: false
      sGroup: 3
    - lines_out:
      - L914
      sources_out: []
      min_fault_a: 482.15
      floor_a: 125.32
      blind: false
      sGroup: 3
    - lines_out: []
      sources_out: []
      min_fault_a: 479.34
      floor_a: 218.83
      blind: false
      sGroup: 3
    - lines_out:
      - L1213
      sources_out: []
      min_fault_a: 479.17
      floor_a: 125.82
      blind: false
      sGroup: 3
    - lines_out:
      - L1011
      sources_out: []
      min_fault_a: 478.72
      floor_a: 112.12
      blind: false
      sGroup: 3
    - lines_out:
      - L1314
      sources_out: []
      min_fault_a: 478.33
      floor_a: 114.87
      blind: false
      sGroup: 3
    - lines_out:
      - L79
      sources_out:
      - S8
      min_fault_a: 477.92
      floor_a: 137.28
      blind: false
      sGroup: 3
    - lines_out:
      - L612
      sources_out: []
      min_fault_a: 477.61
      floor_a: 133.47
      blind: false
      sGroup: 3
    - lines_out:
      - L613
      sources_out: []
      min_fault_a: 477.22
      floor_a: 136.38
      blind: false
      sGroup: 3
    - lines_out:
      - L910
      sources_out:
      - S2
      min_fault_a: 476.8
      floor_a: 97.6
      blind: false
      sGroup: 3
    - lines_out:
      - L914
      sources_out:
      - S2
      min_fault_a: 476.46
      floor_a: 100.04
      blind: false
      sGroup: 3
    - lines_out:
      - L56
      sources_out:
      - S6
      min_fault_a: 476.33
      floor_a: 295.61
      blind: false
      sGroup: 3
    - lines_out:
      - L23
      sources_out: []
      min_fault_a: 475.4
      floor_a: 162.78
      blind: false
      sGroup: 3
    - lines_out:
      - L910
      sources_out:
      - S8
      min_fault_a: 475.21
      floor_a: 130.92
      blind: false
      sGroup: 3
    - lines_out:
      - L1011
      sources_out:
      - S2
      min_fault_a: 475.01
      floor_a: 116.97
      blind: false
      sGroup: 3
    - lines_out: []
      sources_out:
      - S2
      min_fault_a: 474.98
      floor_a: 148.33
      blind: false
      sGroup: 3
    - lines_out:
      - L1314
      sources_out:
      - S2
      min_fault_a: 474.97
      floor_a: 125.27
      blind: false
      sGroup: 3
    - lines_out:
      - L1213
      sources_out:
      - S2
      min_fault_a: 474.8
      floor_a: 139.49
      blind: false
      sGroup: 3
    - lines_out:
      - L914
      sources_out:
      - S8
      min_fault_a: 474.49
      floor_a: 127.39
      blind: false
      sGroup: 3
    - lines_out:
      - L78
      sources_out: []
      min_fault_a: 474.13
      floor_a: 125.27
      blind: false
      sGroup: 3
    - lines_out:
      - L78
      sources_out:
      - S8
      min_fault_a: 474.13
      floor_a: 125.27
      blind: false
      sGroup: 3
    - lines_out: []
      sources_out:
      - S8
      min_fault_a: 474.13
      floor_a: 217.93
      blind: false
      sGroup: 3
    - lines_out:
      - L49
      sources_out: []
      min_fault_a: 474.06
      floor_a: 126.15
      blind: false
      sGroup: 3
    - lines_out:
      - L23
      sources_out:
      - S8
      min_fault_a: 474.02
      floor_a: 162.28
      blind: false
      sGroup: 3
    - lines_out:
      - L613
      sources_out:
      - S2
      min_fault_a: 474.02
      floor_a: 150.18
      blind: false
      sGroup: 3
    - lines_out:
      - L1213
      sources_out:
      - S8
      min_fault_a: 473.73
      floor_a: 136.2
      blind: false
      sGroup: 3
    - lines_out:
      - L612
      sources_out:
      - S2
      min_fault_a: 473.34
      floor_a: 150.57
      blind: false
      sGroup: 3
    - lines_out:
      - L23
      sources_out:
      - S2
      min_fault_a: 472.29
      floor_a: 112.66
      blind: false
      sGroup: 3
    - lines_out:
      - L612
      sources_out:
      - S8
      min_fault_a: 472.17
      floor_a: 143.92
      blind: false
      sGroup: 3
    - lines_out:
      - L611
      sources_out: []
      min_fault_a: 472.0
      floor_a: 133.84
      blind: false
      sGroup: 3
    - lines_out:
      - L49
      sources_out:
      - S8
      min_fault_a: 471.89
      floor_a: 133.51
      blind: false
      sGroup: 3
    - lines_out:
      - L1011
      sources_out:
      - S8
      min_fault_a: 471.59
      floor_a: 117.14
      blind: false
      sGroup: 3
    - lines_out:
      - L613
      sources_out:
      - S8
      min_fault_a: 471.35
      floor_a: 146.19
      blind: false
      sGroup: 3
    - lines_out:
      - L1314
      sources_out:
      - S8
      min_fault_a: 471.04
      floor_a: 125.58
      blind: false
      sGroup: 3
    - lines_out:
      - L49
      sources_out:
      - S2
      min_fault_a: 470.5
      floor_a: 59.71
      blind: false
      sGroup: 3
    - lines_out:
      - L611
      sources_out:
      - S2
      min_fault_a: 468.74
      floor_a: 146.51
      blind: false
      sGroup: 3
    - lines_out:
      - L24
      sources_out:
      - S3
      min_fault_a: 468.42
      floor_a: 195.36
      blind: false
      sGroup: 3
    - lines_out:
      - L78
      sources_out:
      - S2
      min_fault_a: 466.29
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L56
      sources_out:
      - S3
      min_fault_a: 465.77
      floor_a: 286.08
      blind: false
      sGroup: 4
    - lines_out:
      - L611
      sources_out:
      - S8
      min_fault_a: 465.42
      floor_a: 142.82
      blind: false
      sGroup: 4
    - lines_out:
      - L47
      sources_out:
      - S8
      min_fault_a: 461.7
      floor_a: 137.28
      blind: false
      sGroup: 4
    - lines_out:
      - L23
      sources_out:
      - S3
      min_fault_a: 459.56
      floor_a: 163.97
      blind: false
      sGroup: 4
    - lines_out:
      - L47
      sources_out: []
      min_fault_a: 458.2
      floor_a: 118.68
      blind: false
      sGroup: 4
    - lines_out:
      - L47
      sources_out:
      - S2
      min_fault_a: 449.04
      floor_a: 75.24
      blind: false
      sGroup: 4
    - lines_out:
      - L79
      sources_out:
      - S3
      min_fault_a: 442.59
      floor_a: 77.77
      blind: false
      sGroup: 4
    - lines_out:
      - L914
      sources_out:
      - S3
      min_fault_a: 434.74
      floor_a: 106.02
      blind: false
      sGroup: 4
    - lines_out:
      - L910
      sources_out:
      - S3
      min_fault_a: 434.33
      floor_a: 102.91
      blind: false
      sGroup: 4
    - lines_out: []
      sources_out:
      - S3
      min_fault_a: 434.22
      floor_a: 161.44
      blind: false
      sGroup: 4
    - lines_out:
      - L1213
      sources_out:
      - S3
      min_fault_a: 434.02
      floor_a: 153.0
      blind: false
      sGroup: 4
    - lines_out:
      - L34
      sources_out:
      - S3
      min_fault_a: 433.48
      floor_a: 69.95
      blind: false
      sGroup: 4
    - lines_out:
      - L1011
      sources_out:
      - S3
      min_fault_a: 432.99
      floor_a: 130.42
      blind: false
      sGroup: 4
    - lines_out:
      - L613
      sources_out:
      - S3
      min_fault_a: 432.85
      floor_a: 166.83
      blind: false
      sGroup: 4
    - lines_out:
      - L1314
      sources_out:
      - S3
      min_fault_a: 432.5
      floor_a: 139.43
      blind: false
      sGroup: 4
    - lines_out:
      - L612
      sources_out:
      - S3
      min_fault_a: 432.39
      floor_a: 165.85
      blind: false
      sGroup: 4
    - lines_out:
      - L49
      sources_out:
      - S3
      min_fault_a: 428.61
      floor_a: 84.56
      blind: false
      sGroup: 4
    - lines_out:
      - L611
      sources_out:
      - S3
      min_fault_a: 428.15
      floor_a: 163.61
      blind: false
      sGroup: 4
    - lines_out:
      - L78
      sources_out:
      - S3
      min_fault_a: 426.06
      floor_a: 66.18
      blind: false
      sGroup: 4
    - lines_out:
      - L47
      sources_out:
      - S3
      min_fault_a: 420.83
      floor_a: 132.62
      blind: false
      sGroup: 4
    - lines_out:
      - L15
      sources_out:
      - S1
      min_fault_a: 343.12
      floor_a: 153.04
      blind: false
      sGroup: 5
    - lines_out:
      - L12
      sources_out:
      - S1
      min_fault_a: 343.08
      floor_a: 153.04
      blind: false
      sGroup: 5
    - lines_out:
      - L12
      sources_out: []
      min_fault_a: 342.55
      floor_a: 168.98
      blind: false
      sGroup: 5
    - lines_out:
      - L45
      sources_out:
      - S1
      min_fault_a: 338.72
      floor_a: 124.64
      blind: false
      sGroup: 5
    - lines_out:
      - L12
      sources_out:
      - S8
      min_fault_a: 315.14
      floor_a: 122.08
      blind: false
      sGroup: 5
    - lines_out:
      - L12
      sources_out:
      - S6
      min_fault_a: 300.17
      floor_a: 112.33
      blind: false
      sGroup: 5
    - lines_out:
      - L34
      sources_out:
      - S1
      min_fault_a: 293.96
      floor_a: 175.14
      blind: false
      sGroup: 5
    - lines_out:
      - L24
      sources_out:
      - S1
      min_fault_a: 289.69
      floor_a: 160.8
      blind: false
      sGroup: 5
    - lines_out:
      - L79
      sources_out:
      - S1
      min_fault_a: 277.82
      floor_a: 139.81
      blind: false
      sGroup: 6
    - lines_out:
      - L12
      sources_out:
      - S2
      min_fault_a: 272.79
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L910
      sources_out:
      - S1
      min_fault_a: 271.89
      floor_a: 128.38
      blind: false
      sGroup: 6
    - lines_out:
      - L914
      sources_out:
      - S1
      min_fault_a: 270.36
      floor_a: 125.43
      blind: false
      sGroup: 6
    - lines_out:
      - L49
      sources_out:
      - S1
      min_fault_a: 269.77
      floor_a: 126.33
      blind: false
      sGroup: 6
    - lines_out:
      - L56
      sources_out:
      - S1
      min_fault_a: 268.85
      floor_a: 196.71
      blind: false
      sGroup: 6
    - lines_out: []
      sources_out:
      - S1
      min_fault_a: 267.25
      floor_a: 202.45
      blind: false
      sGroup: 6
    - lines_out:
      - L1213
      sources_out:
      - S1
      min_fault_a: 266.94
      floor_a: 148.26
      blind: false
      sGroup: 6
    - lines_out:
      - L612
      sources_out:
      - S1
      min_fault_a: 265.4
      floor_a: 155.29
      blind: false
      sGroup: 6
    - lines_out:
      - L613
      sources_out:
      - S1
      min_fault_a: 263.65
      floor_a: 151.94
      blind: false
      sGroup: 6
    - lines_out:
      - L1011
      sources_out:
      - S1
      min_fault_a: 263.55
      floor_a: 131.31
      blind: false
      sGroup: 6
    - lines_out:
      - L1314
      sources_out:
      - S1
      min_fault_a: 262.76
      floor_a: 133.75
      blind: false
      sGroup: 6
    - lines_out:
      - L47
      sources_out:
      - S1
      min_fault_a: 261.18
      floor_a: 119.29
      blind: false
      sGroup: 6
    - lines_out:
      - L611
      sources_out:
      - S1
      min_fault_a: 255.35
      floor_a: 149.77
      blind: false
      sGroup: 6
    - lines_out:
      - L78
      sources_out:
      - S1
      min_fault_a: 248.04
      floor_a: 126.37
      blind: false
      sGroup: 6
    - lines_out:
      - L23
      sources_out:
      - S1
      min_fault_a: 240.62
      floor_a: 90.73
      blind: false
      sGroup: 6
    - lines_out:
      - L12
      sources_out:
      - S3
      min_fault_a: 221.83
      floor_a: 50.0
      blind: false
      sGroup: 7
  R32:
    relay: R32
    width_a: 40.0
    groups:
    - sGroup: 1
      lower_a: 401.5
      upper_a: 441.5
      StrVal: 324.67
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 2
      lower_a: 321.5
      upper_a: 361.5
      StrVal: 189.07
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 3
      lower_a: 281.5
      upper_a: 321.5
      StrVal: 208.72
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 4
      lower_a: 241.5
      upper_a: 281.5
      StrVal: 120.75
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 5
      lower_a: 201.5
      upper_a: 241.5
      StrVal: 100.75
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 6
      lower_a: 121.5
      upper_a: 161.5
      StrVal: 60.75
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 7
      lower_a: 81.5
      upper_a: 121.5
      StrVal: 50.0
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 8
      lower_a: 123.19
      upper_a: 163.19
      StrVal: 123.19
      TmMult: 0.025
      curve: standard inverse/IEC
    selection:
    - lines_out:
      - L34
      sources_out:
      - S1
      min_fault_a: 441.5
      floor_a: 299.81
      blind: false
      sGroup: 1
    - lines_out:
      - L34
      sources_out:
      - S6
      min_fault_a: 439.07
      floor_a: 324.67
      blind: false
      sGroup: 1
    - lines_out:
      - L34
      sources_out:
      - S2
      min_fault_a: 439.05
      floor_a: 323.77
      blind: false
      sGroup: 1
    - lines_out:
      - L34
      sources_out:
      - S8
      min_fault_a: 438.95
      floor_a: 318.45
      blind: false
      sGroup: 1
    - lines_out:
      - L34
      sources_out: []
      min_fault_a: 438.89
      floor_a: 314.36
      blind: false
      sGroup: 1
    - lines_out:
      - L24
      sources_out:
      - S2
      min_fault_a: 349.78
      floor_a: 127.65
      blind: false
      sGroup: 2
    - lines_out:
      - L12
      sources_out:
      - S2
      min_fault_a: 338.72
      floor_a: 166.62
      blind: false
      sGroup: 2
    - lines_out:
      - L79
      sources_out:
      - S2
      min_fault_a: 335.97
      floor_a: 154.37
      blind: false
      sGroup: 2
    - lines_out:
      - L25
      sources_out:
      - S2
      min_fault_a: 333.43
      floor_a: 138.19
      blind: false
      sGroup: 2
    - lines_out:
      - L910
      sources_out:
      - S2
      min_fault_a: 332.73
      floor_a: 148.38
      blind: false
      sGroup: 2
    - lines_out:
      - L914
      sources_out:
      - S2
      min_fault_a: 331.84
      floor_a: 146.68
      blind: false
      sGroup: 2
    - lines_out:
      - L56
      sources_out:
      - S2
      min_fault_a: 331.43
      floor_a: 146.76
      blind: false
      sGroup: 2
    - lines_out: []
      sources_out:
      - S2
      min_fault_a: 330.75
      floor_a: 166.83
      blind: false
      sGroup: 2
    - lines_out:
      - L1213
      sources_out:
      - S2
      min_fault_a: 330.56
      floor_a: 144.08
      blind: false
      sGroup: 2
    - lines_out:
      - L24
      sources_out: []
      min_fault_a: 330.39
      floor_a: 79.11
      blind: false
      sGroup: 2
    - lines_out:
      - L45
      sources_out:
      - S2
      min_fault_a: 330.21
      floor_a: 142.07
      blind: false
      sGroup: 2
    - lines_out:
      - L49
      sources_out:
      - S2
      min_fault_a: 330.17
      floor_a: 147.49
      blind: false
      sGroup: 2
    - lines_out:
      - L612
      sources_out:
      - S2
      min_fault_a: 329.85
      floor_a: 142.71
      blind: false
      sGroup: 2
    - lines_out:
      - L613
      sources_out:
      - S2
      min_fault_a: 328.89
      floor_a: 140.87
      blind: false
      sGroup: 2
    - lines_out:
      - L1011
      sources_out:
      - S2
      min_fault_a: 328.5
      floor_a: 140.15
      blind: false
      sGroup: 2
    - lines_out:
      - L1314
      sources_out:
      - S2
      min_fault_a: 328.02
      floor_a: 139.24
      blind: false
      sGroup: 2
    - lines_out:
      - L79
      sources_out:
      - S1
      min_fault_a: 327.22
      floor_a: 111.47
      blind: false
      sGroup: 2
    - lines_out:
      - L45
      sources_out: []
      min_fault_a: 326.36
      floor_a: 119.83
      blind: false
      sGroup: 2
    - lines_out:
      - L24
      sources_out:
      - S1
      min_fault_a: 326.1
      floor_a: 189.07
      blind: false
      sGroup: 2
    - lines_out:
      - L79
      sources_out: []
      min_fault_a: 325.85
      floor_a: 125.71
      blind: false
      sGroup: 2
    - lines_out:
      - L45
      sources_out:
      - S1
      min_fault_a: 325.42
      floor_a: 155.14
      blind: false
      sGroup: 2
    - lines_out:
      - L611
      sources_out:
      - S2
      min_fault_a: 324.56
      floor_a: 132.58
      blind: false
      sGroup: 2
    - lines_out:
      - L910
      sources_out:
      - S1
      min_fault_a: 323.89
      floor_a: 119.26
      blind: false
      sGroup: 2
    - lines_out:
      - L914
      sources_out:
      - S1
      min_fault_a: 323.05
      floor_a: 120.27
      blind: false
      sGroup: 2
    - lines_out:
      - L910
      sources_out: []
      min_fault_a: 322.57
      floor_a: 119.64
      blind: false
      sGroup: 2
    - lines_out:
      - L914
      sources_out: []
      min_fault_a: 321.73
      floor_a: 118.04
      blind: false
      sGroup: 2
    - lines_out:
      - L56
      sources_out: []
      min_fault_a: 321.7
      floor_a: 118.87
      blind: false
      sGroup: 2
    - lines_out: []
      sources_out:
      - S1
      min_fault_a: 321.47
      floor_a: 307.99
      blind: true
      sGroup: 1
    - lines_out:
      - L1213
      sources_out:
      - S1
      min_fault_a: 321.3
      floor_a: 154.49
      blind: false
      sGroup: 3
    - lines_out:
      - L15
      sources_out:
      - S2
      min_fault_a: 320.7
      floor_a: 130.3
      blind: false
      sGroup: 3
    - lines_out:
      - L612
      sources_out:
      - S1
      min_fault_a: 320.57
      floor_a: 154.79
      blind: false
      sGroup: 3
    - lines_out: []
      sources_out: []
      min_fault_a: 320.26
      floor_a: 159.35
      blind: false
      sGroup: 3
    - lines_out:
      - L1213
      sources_out: []
      min_fault_a: 320.1
      floor_a: 114.75
      blind: false
      sGroup: 3
    - lines_out:
      - L49
      sources_out: []
      min_fault_a: 319.92
      floor_a: 118.65
      blind: false
      sGroup: 3
    - lines_out:
      - L613
      sources_out:
      - S1
      min_fault_a: 319.65
      floor_a: 152.39
      blind: false
      sGroup: 3
    - lines_out:
      - L1011
      sources_out:
      - S1
      min_fault_a: 319.51
      floor_a: 144.94
      blind: false
      sGroup: 3
    - lines_out:
      - L612
      sources_out: []
      min_fault_a: 319.38
      floor_a: 113.37
      blind: false
      sGroup: 3
    - lines_out:
      - L1314
      sources_out:
      - S1
      min_fault_a: 319.1
      floor_a: 146.43
      blind: false
      sGroup: 3
    - lines_out:
      - L12
      sources_out:
      - S1
      min_fault_a: 318.73
      floor_a: 176.54
      blind: false
      sGroup: 3
    - lines_out:
      - L15
      sources_out:
      - S1
      min_fault_a: 318.73
      floor_a: 161.96
      blind: false
      sGroup: 3
    - lines_out:
      - L56
      sources_out:
      - S1
      min_fault_a: 318.5
      floor_a: 188.41
      blind: false
      sGroup: 3
    - lines_out:
      - L613
      sources_out: []
      min_fault_a: 318.46
      floor_a: 111.61
      blind: false
      sGroup: 3
    - lines_out:
      - L15
      sources_out: []
      min_fault_a: 318.45
      floor_a: 137.47
      blind: false
      sGroup: 3
    - lines_out:
      - L1011
      sources_out: []
      min_fault_a: 318.28
      floor_a: 111.29
      blind: false
      sGroup: 3
    - lines_out:
      - L49
      sources_out:
      - S1
      min_fault_a: 318.21
      floor_a: 104.88
      blind: false
      sGroup: 3
    - lines_out:
      - L47
      sources_out:
      - S2
      min_fault_a: 318.03
      floor_a: 143.05
      blind: false
      sGroup: 3
    - lines_out:
      - L1314
      sources_out: []
      min_fault_a: 317.86
      floor_a: 110.49
      blind: false
      sGroup: 3
    - lines_out:
      - L12
      sources_out: []
      min_fault_a: 317.35
      floor_a: 124.13
      blind: false
      sGroup: 3
    - lines_out:
      - L611
      sources_out:
      - S1
      min_fault_a: 315.44
      floor_a: 153.35
      blind: false
      sGroup: 3
    - lines_out:
      - L25
      sources_out: []
      min_fault_a: 314.8
      floor_a: 91.1
      blind: false
      sGroup: 3
    - lines_out:
      - L611
      sources_out: []
      min_fault_a: 314.29
      floor_a: 103.61
      blind: false
      sGroup: 3
    - lines_out:
      - L25
      sources_out:
      - S1
      min_fault_a: 313.14
      floor_a: 208.72
      blind: false
      sGroup: 3
    - lines_out:
      - L78
      sources_out:
      - S2
      min_fault_a: 312.39
      floor_a: 112.19
      blind: false
      sGroup: 3
    - lines_out:
      - L47
      sources_out: []
      min_fault_a: 310.49
      floor_a: 114.52
      blind: false
      sGroup: 3
    - lines_out:
      - L47
      sources_out:
      - S1
      min_fault_a: 308.56
      floor_a: 101.45
      blind: false
      sGroup: 3
    - lines_out:
      - L79
      sources_out:
      - S8
      min_fault_a: 305.48
      floor_a: 89.48
      blind: false
      sGroup: 3
    - lines_out:
      - L910
      sources_out:
      - S8
      min_fault_a: 303.52
      floor_a: 85.94
      blind: false
      sGroup: 3
    - lines_out:
      - L914
      sources_out:
      - S8
      min_fault_a: 302.52
      floor_a: 84.03
      blind: false
      sGroup: 3
    - lines_out:
      - L12
      sources_out:
      - S8
      min_fault_a: 302.44
      floor_a: 115.94
      blind: false
      sGroup: 3
    - lines_out:
      - L49
      sources_out:
      - S8
      min_fault_a: 302.18
      floor_a: 87.41
      blind: false
      sGroup: 3
    - lines_out:
      - L78
      sources_out: []
      min_fault_a: 302.01
      floor_a: 82.91
      blind: false
      sGroup: 3
    - lines_out:
      - L78
      sources_out:
      - S8
      min_fault_a: 302.01
      floor_a: 82.91
      blind: false
      sGroup: 3
    - lines_out: []
      sources_out:
      - S8
      min_fault_a: 302.01
      floor_a: 121.16
      blind: false
      sGroup: 3
    - lines_out:
      - L1213
      sources_out:
      - S8
      min_fault_a: 301.78
      floor_a: 82.47
      blind: false
      sGroup: 3
    - lines_out:
      - L612
      sources_out:
      - S8
      min_fault_a: 301.07
      floor_a: 81.09
      blind: false
      sGroup: 3
    - lines_out:
      - L56
      sources_out:
      - S8
      min_fault_a: 300.31
      floor_a: 80.62
      blind: false
      sGroup: 3
    - lines_out:
      - L613
      sources_out:
      - S8
      min_fault_a: 300.01
      floor_a: 79.06
      blind: false
      sGroup: 3
    - lines_out:
      - L1011
      sources_out:
      - S8
      min_fault_a: 299.26
      floor_a: 77.66
      blind: false
      sGroup: 3
    - lines_out:
      - L45
      sources_out:
      - S8
      min_fault_a: 298.94
      floor_a: 75.66
      blind: false
      sGroup: 3
    - lines_out:
      - L1314
      sources_out:
      - S8
      min_fault_a: 298.67
      floor_a: 76.54
      blind: false
      sGroup: 3
    - lines_out:
      - L24
      sources_out:
      - S8
      min_fault_a: 298.51
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out:
      - L25
      sources_out:
      - S8
      min_fault_a: 295.96
      floor_a: 57.8
      blind: false
      sGroup: 3
    - lines_out:
      - L611
      sources_out:
      - S8
      min_fault_a: 295.3
      floor_a: 70.05
      blind: false
      sGroup: 3
    - lines_out:
      - L78
      sources_out:
      - S1
      min_fault_a: 294.21
      floor_a: 107.9
      blind: false
      sGroup: 3
    - lines_out:
      - L79
      sources_out:
      - S6
      min_fault_a: 294.02
      floor_a: 72.23
      blind: false
      sGroup: 3
    - lines_out:
      - L47
      sources_out:
      - S8
      min_fault_a: 293.44
      floor_a: 89.48
      blind: false
      sGroup: 3
    - lines_out:
      - L15
      sources_out:
      - S8
      min_fault_a: 293.42
      floor_a: 97.99
      blind: false
      sGroup: 3
    - lines_out:
      - L12
      sources_out:
      - S6
      min_fault_a: 291.54
      floor_a: 119.26
      blind: false
      sGroup: 3
    - lines_out:
      - L910
      sources_out:
      - S6
      min_fault_a: 290.55
      floor_a: 65.75
      blind: false
      sGroup: 3
    - lines_out:
      - L914
      sources_out:
      - S6
      min_fault_a: 290.45
      floor_a: 65.57
      blind: false
      sGroup: 3
    - lines_out:
      - L1314
      sources_out:
      - S6
      min_fault_a: 286.68
      floor_a: 58.23
      blind: false
      sGroup: 3
    - lines_out:
      - L1011
      sources_out:
      - S6
      min_fault_a: 286.37
      floor_a: 57.64
      blind: false
      sGroup: 3
    - lines_out:
      - L1213
      sources_out:
      - S6
      min_fault_a: 285.03
      floor_a: 55.09
      blind: false
      sGroup: 3
    - lines_out: []
      sources_out:
      - S6
      min_fault_a: 284.91
      floor_a: 106.87
      blind: false
      sGroup: 3
    - lines_out:
      - L49
      sources_out:
      - S6
      min_fault_a: 284.38
      floor_a: 63.22
      blind: false
      sGroup: 3
    - lines_out:
      - L612
      sources_out:
      - S6
      min_fault_a: 284.31
      floor_a: 53.76
      blind: false
      sGroup: 3
    - lines_out:
      - L613
      sources_out:
      - S6
      min_fault_a: 284.08
      floor_a: 53.31
      blind: false
      sGroup: 3
    - lines_out:
      - L611
      sources_out:
      - S6
      min_fault_a: 282.46
      floor_a: 50.19
      blind: false
      sGroup: 3
    - lines_out:
      - L45
      sources_out:
      - S6
      min_fault_a: 282.33
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out:
      - L47
      sources_out:
      - S6
      min_fault_a: 276.51
      floor_a: 61.43
      blind: false
      sGroup: 4
    - lines_out:
      - L25
      sources_out:
      - S6
      min_fault_a: 269.42
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L24
      sources_out:
      - S6
      min_fault_a: 265.56
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L24
      sources_out:
      - S3
      min_fault_a: 265.01
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L78
      sources_out:
      - S6
      min_fault_a: 262.93
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L56
      sources_out:
      - S6
      min_fault_a: 261.2
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L15
      sources_out:
      - S6
      min_fault_a: 259.01
      floor_a: 85.3
      blind: false
      sGroup: 4
    - lines_out:
      - L25
      sources_out:
      - S3
      min_fault_a: 220.32
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L47
      sources_out:
      - S3
      min_fault_a: 151.52
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L12
      sources_out:
      - S3
      min_fault_a: 146.81
      floor_a: 123.19
      blind: true
      sGroup: 8
    - lines_out:
      - L79
      sources_out:
      - S3
      min_fault_a: 144.0
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L56
      sources_out:
      - S3
      min_fault_a: 141.75
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out: []
      sources_out:
      - S3
      min_fault_a: 135.68
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L612
      sources_out:
      - S3
      min_fault_a: 134.8
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L78
      sources_out:
      - S3
      min_fault_a: 134.42
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L1213
      sources_out:
      - S3
      min_fault_a: 134.39
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L613
      sources_out:
      - S3
      min_fault_a: 134.19
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L611
      sources_out:
      - S3
      min_fault_a: 130.13
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L1011
      sources_out:
      - S3
      min_fault_a: 129.7
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L1314
      sources_out:
      - S3
      min_fault_a: 128.93
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L910
      sources_out:
      - S3
      min_fault_a: 126.72
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L914
      sources_out:
      - S3
      min_fault_a: 126.15
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L49
      sources_out:
      - S3
      min_fault_a: 125.85
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L45
      sources_out:
      - S3
      min_fault_a: 121.61
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L15
      sources_out:
      - S3
      min_fault_a: 107.01
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L34
      sources_out:
      - S3
      min_fault_a: 26.45
      floor_a: 50.0
      blind: true
      sGroup: 7
  R34:
    relay: R34
    width_a: 45.0
    groups:
    - sGroup: 1
      lower_a: 425.68
      upper_a: 470.68
      StrVal: 372.82
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 2
      lower_a: 380.68
      upper_a: 425.68
      StrVal: 375.36
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 3
      lower_a: 335.68
      upper_a: 380.68
      StrVal: 313.42
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 4
      lower_a: 290.68
      upper_a: 335.68
      StrVal: 172.61
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 5
      lower_a: 245.68
      upper_a: 290.68
      StrVal: 212.9
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 6
      lower_a: 200.68
      upper_a: 245.68
      StrVal: 185.04
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 7
      lower_a: 155.68
      upper_a: 200.68
      StrVal: 115.47
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 8
      lower_a: 110.68
      upper_a: 155.68
      StrVal: 55.34
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 9
      lower_a: 50.0
      upper_a: 95.0
      StrVal: 50.0
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 10
      lower_a: 223.55
      upper_a: 268.55
      StrVal: 223.55
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 11
      lower_a: 249.97
      upper_a: 294.97
      StrVal: 249.97
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 12
      lower_a: 250.74
      upper_a: 295.74
      StrVal: 250.74
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 13
      lower_a: 259.03
      upper_a: 304.03
      StrVal: 259.03
      TmMult: 0.025
      curve: standard inverse/IEC
    selection:
    - lines_out:
      - L24
      sources_out:
      - S6
      min_fault_a: 470.68
      floor_a: 372.82
      blind: false
      sGroup: 1
    - lines_out:
      - L24
      sources_out:
      - S8
      min_fault_a: 445.44
      floor_a: 311.41
      blind: false
      sGroup: 1
    - lines_out:
      - L23
      sources_out:
      - S1
      min_fault_a: 441.44
      floor_a: 304.84
      blind: false
      sGroup: 1
    - lines_out:
      - L23
      sources_out:
      - S8
      min_fault_a: 439.03
      floor_a: 325.28
      blind: false
      sGroup: 1
    - lines_out:
      - L23
      sources_out:
      - S2
      min_fault_a: 439.02
      floor_a: 324.49
      blind: false
      sGroup: 1
    - lines_out:
      - L23
      sources_out: []
      min_fault_a: 438.88
      floor_a: 317.63
      blind: false
      sGroup: 1
    - lines_out:
      - L23
      sources_out:
      - S6
      min_fault_a: 436.47
      floor_a: 334.89
      blind: false
      sGroup: 1
    - lines_out:
      - L24
      sources_out:
      - S1
      min_fault_a: 427.67
      floor_a: 248.84
      blind: false
      sGroup: 1
    - lines_out:
      - L25
      sources_out:
      - S6
      min_fault_a: 427.26
      floor_a: 320.57
      blind: false
      sGroup: 1
    - lines_out:
      - L56
      sources_out:
      - S6
      min_fault_a: 423.31
      floor_a: 325.75
      blind: false
      sGroup: 2
    - lines_out:
      - L15
      sources_out:
      - S6
      min_fault_a: 420.9
      floor_a: 331.54
      blind: false
      sGroup: 2
    - lines_out:
      - L78
      sources_out:
      - S6
      min_fault_a: 420.83
      floor_a: 323.2
      blind: false
      sGroup: 2
    - lines_out:
      - L24
      sources_out: []
      min_fault_a: 416.92
      floor_a: 245.6
      blind: false
      sGroup: 2
    - lines_out:
      - L45
      sources_out:
      - S6
      min_fault_a: 412.32
      floor_a: 290.16
      blind: false
      sGroup: 2
    - lines_out:
      - L25
      sources_out:
      - S8
      min_fault_a: 406.74
      floor_a: 271.13
      blind: false
      sGroup: 2
    - lines_out:
      - L611
      sources_out:
      - S6
      min_fault_a: 406.57
      floor_a: 288.24
      blind: false
      sGroup: 2
    - lines_out:
      - L613
      sources_out:
      - S6
      min_fault_a: 405.05
      floor_a: 284.87
      blind: false
      sGroup: 2
    - lines_out:
      - L612
      sources_out:
      - S6
      min_fault_a: 404.83
      floor_a: 284.38
      blind: false
      sGroup: 2
    - lines_out: []
      sources_out:
      - S6
      min_fault_a: 404.31
      floor_a: 375.36
      blind: false
      sGroup: 2
    - lines_out:
      - L1213
      sources_out:
      - S6
      min_fault_a: 404.19
      floor_a: 282.95
      blind: false
      sGroup: 2
    - lines_out:
      - L1011
      sources_out:
      - S6
      min_fault_a: 402.95
      floor_a: 280.17
      blind: false
      sGroup: 2
    - lines_out:
      - L1314
      sources_out:
      - S6
      min_fault_a: 402.66
      floor_a: 279.53
      blind: false
      sGroup: 2
    - lines_out:
      - L47
      sources_out:
      - S6
      min_fault_a: 401.15
      floor_a: 291.67
      blind: false
      sGroup: 2
    - lines_out:
      - L49
      sources_out:
      - S6
      min_fault_a: 400.25
      floor_a: 274.03
      blind: false
      sGroup: 2
    - lines_out:
      - L611
      sources_out:
      - S8
      min_fault_a: 399.5
      floor_a: 261.04
      blind: false
      sGroup: 2
    - lines_out:
      - L914
      sources_out:
      - S6
      min_fault_a: 399.08
      floor_a: 271.51
      blind: false
      sGroup: 2
    - lines_out:
      - L910
      sources_out:
      - S6
      min_fault_a: 398.99
      floor_a: 271.29
      blind: false
      sGroup: 2
    - lines_out:
      - L45
      sources_out:
      - S8
      min_fault_a: 398.95
      floor_a: 254.93
      blind: false
      sGroup: 2
    - lines_out:
      - L1314
      sources_out:
      - S8
      min_fault_a: 396.34
      floor_a: 254.02
      blind: false
      sGroup: 2
    - lines_out:
      - L15
      sources_out:
      - S8
      min_fault_a: 396.25
      floor_a: 264.32
      blind: false
      sGroup: 2
    - lines_out:
      - L79
      sources_out:
      - S6
      min_fault_a: 395.82
      floor_a: 264.21
      blind: false
      sGroup: 2
    - lines_out:
      - L1011
      sources_out:
      - S8
      min_fault_a: 395.79
      floor_a: 252.8
      blind: false
      sGroup: 2
    - lines_out:
      - L613
      sources_out:
      - S8
      min_fault_a: 395.11
      floor_a: 251.25
      blind: false
      sGroup: 2
    - lines_out:
      - L25
      sources_out:
      - S1
      min_fault_a: 394.43
      floor_a: 230.26
      blind: false
      sGroup: 2
    - lines_out:
      - L612
      sources_out:
      - S8
      min_fault_a: 394.12
      floor_a: 249.03
      blind: false
      sGroup: 2
    - lines_out:
      - L1213
      sources_out:
      - S8
      min_fault_a: 393.45
      floor_a: 247.55
      blind: false
      sGroup: 2
    - lines_out:
      - L78
      sources_out: []
      min_fault_a: 393.23
      floor_a: 247.08
      blind: false
      sGroup: 2
    - lines_out:
      - L78
      sources_out:
      - S8
      min_fault_a: 393.23
      floor_a: 247.08
      blind: false
      sGroup: 2
    - lines_out: []
      sources_out:
      - S8
      min_fault_a: 393.23
      floor_a: 359.23
      blind: false
      sGroup: 2
    - lines_out:
      - L914
      sources_out:
      - S8
      min_fault_a: 392.69
      floor_a: 245.85
      blind: false
      sGroup: 2
    - lines_out:
      - L910
      sources_out:
      - S8
      min_fault_a: 391.76
      floor_a: 243.76
      blind: false
      sGroup: 2
    - lines_out:
      - L56
      sources_out:
      - S8
      min_fault_a: 391.29
      floor_a: 249.53
      blind: false
      sGroup: 2
    - lines_out:
      - L49
      sources_out:
      - S8
      min_fault_a: 391.06
      floor_a: 242.13
      blind: false
      sGroup: 2
    - lines_out:
      - L12
      sources_out:
      - S6
      min_fault_a: 390.68
      floor_a: 264.67
      blind: false
      sGroup: 2
    - lines_out:
      - L25
      sources_out: []
      min_fault_a: 390.47
      floor_a: 231.95
      blind: false
      sGroup: 2
    - lines_out:
      - L47
      sources_out:
      - S8
      min_fault_a: 390.08
      floor_a: 275.87
      blind: false
      sGroup: 2
    - lines_out:
      - L79
      sources_out:
      - S8
      min_fault_a: 390.03
      floor_a: 239.87
      blind: false
      sGroup: 2
    - lines_out:
      - L12
      sources_out:
      - S8
      min_fault_a: 388.95
      floor_a: 246.34
      blind: false
      sGroup: 2
    - lines_out:
      - L611
      sources_out:
      - S1
      min_fault_a: 387.17
      floor_a: 252.99
      blind: false
      sGroup: 2
    - lines_out:
      - L45
      sources_out:
      - S1
      min_fault_a: 386.88
      floor_a: 204.63
      blind: false
      sGroup: 2
    - lines_out:
      - L12
      sources_out:
      - S1
      min_fault_a: 386.18
      floor_a: 215.55
      blind: false
      sGroup: 2
    - lines_out:
      - L15
      sources_out:
      - S1
      min_fault_a: 386.18
      floor_a: 215.55
      blind: false
      sGroup: 2
    - lines_out:
      - L12
      sources_out: []
      min_fault_a: 384.13
      floor_a: 220.56
      blind: false
      sGroup: 2
    - lines_out:
      - L1314
      sources_out:
      - S1
      min_fault_a: 383.46
      floor_a: 263.49
      blind: false
      sGroup: 2
    - lines_out:
      - L613
      sources_out:
      - S1
      min_fault_a: 383.09
      floor_a: 249.91
      blind: false
      sGroup: 2
    - lines_out:
      - L1011
      sources_out:
      - S1
      min_fault_a: 383.08
      floor_a: 265.71
      blind: false
      sGroup: 2
    - lines_out:
      - L611
      sources_out: []
      min_fault_a: 383.07
      floor_a: 221.41
      blind: false
      sGroup: 2
    - lines_out:
      - L612
      sources_out:
      - S1
      min_fault_a: 382.25
      floor_a: 248.56
      blind: false
      sGroup: 2
    - lines_out:
      - L24
      sources_out:
      - S2
      min_fault_a: 381.76
      floor_a: 205.31
      blind: false
      sGroup: 2
    - lines_out:
      - L1213
      sources_out:
      - S1
      min_fault_a: 381.45
      floor_a: 252.32
      blind: false
      sGroup: 2
    - lines_out:
      - L47
      sources_out:
      - S1
      min_fault_a: 381.36
      floor_a: 266.5
      blind: false
      sGroup: 2
    - lines_out: []
      sources_out:
      - S1
      min_fault_a: 381.3
      floor_a: 356.38
      blind: false
      sGroup: 2
    - lines_out:
      - L914
      sources_out:
      - S1
      min_fault_a: 379.84
      floor_a: 279.55
      blind: false
      sGroup: 3
    - lines_out:
      - L56
      sources_out:
      - S1
      min_fault_a: 379.81
      floor_a: 205.83
      blind: false
      sGroup: 3
    - lines_out:
      - L1314
      sources_out: []
      min_fault_a: 379.72
      floor_a: 213.97
      blind: false
      sGroup: 3
    - lines_out:
      - L49
      sources_out:
      - S1
      min_fault_a: 379.64
      floor_a: 271.3
      blind: false
      sGroup: 3
    - lines_out:
      - L1011
      sources_out: []
      min_fault_a: 379.33
      floor_a: 213.1
      blind: false
      sGroup: 3
    - lines_out:
      - L613
      sources_out: []
      min_fault_a: 379.17
      floor_a: 212.73
      blind: false
      sGroup: 3
    - lines_out:
      - L910
      sources_out:
      - S1
      min_fault_a: 379.13
      floor_a: 279.35
      blind: false
      sGroup: 3
    - lines_out:
      - L612
      sources_out: []
      min_fault_a: 378.32
      floor_a: 210.82
      blind: false
      sGroup: 3
    - lines_out:
      - L15
      sources_out: []
      min_fault_a: 378.08
      floor_a: 211.75
      blind: false
      sGroup: 3
    - lines_out:
      - L47
      sources_out: []
      min_fault_a: 377.81
      floor_a: 262.32
      blind: false
      sGroup: 3
    - lines_out:
      - L1213
      sources_out: []
      min_fault_a: 377.64
      floor_a: 209.33
      blind: false
      sGroup: 3
    - lines_out: []
      sources_out: []
      min_fault_a: 377.49
      floor_a: 345.93
      blind: true
      sGroup: 1
    - lines_out:
      - L45
      sources_out: []
      min_fault_a: 377.41
      floor_a: 203.83
      blind: false
      sGroup: 3
    - lines_out:
      - L79
      sources_out:
      - S1
      min_fault_a: 376.37
      floor_a: 279.31
      blind: false
      sGroup: 3
    - lines_out:
      - L914
      sources_out: []
      min_fault_a: 376.05
      floor_a: 205.74
      blind: false
      sGroup: 3
    - lines_out:
      - L49
      sources_out: []
      min_fault_a: 375.77
      floor_a: 210.26
      blind: false
      sGroup: 3
    - lines_out:
      - L910
      sources_out: []
      min_fault_a: 375.26
      floor_a: 203.98
      blind: false
      sGroup: 3
    - lines_out:
      - L56
      sources_out: []
      min_fault_a: 375.25
      floor_a: 204.91
      blind: false
      sGroup: 3
    - lines_out:
      - L78
      sources_out:
      - S1
      min_fault_a: 375.1
      floor_a: 252.17
      blind: false
      sGroup: 3
    - lines_out:
      - L79
      sources_out: []
      min_fault_a: 372.3
      floor_a: 209.79
      blind: false
      sGroup: 3
    - lines_out:
      - L78
      sources_out:
      - S2
      min_fault_a: 356.46
      floor_a: 226.61
      blind: false
      sGroup: 3
    - lines_out:
      - L611
      sources_out:
      - S2
      min_fault_a: 348.86
      floor_a: 201.1
      blind: false
      sGroup: 3
    - lines_out:
      - L45
      sources_out:
      - S2
      min_fault_a: 347.28
      floor_a: 207.11
      blind: false
      sGroup: 3
    - lines_out:
      - L15
      sources_out:
      - S2
      min_fault_a: 347.23
      floor_a: 208.63
      blind: false
      sGroup: 3
    - lines_out:
      - L25
      sources_out:
      - S2
      min_fault_a: 345.92
      floor_a: 194.19
      blind: false
      sGroup: 3
    - lines_out:
      - L1314
      sources_out:
      - S2
      min_fault_a: 345.59
      floor_a: 193.89
      blind: false
      sGroup: 3
    - lines_out:
      - L1011
      sources_out:
      - S2
      min_fault_a: 345.14
      floor_a: 192.89
      blind: false
      sGroup: 3
    - lines_out:
      - L613
      sources_out:
      - S2
      min_fault_a: 344.79
      floor_a: 192.09
      blind: false
      sGroup: 3
    - lines_out:
      - L612
      sources_out:
      - S2
      min_fault_a: 343.88
      floor_a: 190.08
      blind: false
      sGroup: 3
    - lines_out:
      - L47
      sources_out:
      - S2
      min_fault_a: 343.76
      floor_a: 301.85
      blind: false
      sGroup: 3
    - lines_out:
      - L1213
      sources_out:
      - S2
      min_fault_a: 343.21
      floor_a: 188.61
      blind: false
      sGroup: 3
    - lines_out: []
      sources_out:
      - S2
      min_fault_a: 343.03
      floor_a: 313.42
      blind: false
      sGroup: 3
    - lines_out:
      - L914
      sources_out:
      - S2
      min_fault_a: 341.93
      floor_a: 206.91
      blind: false
      sGroup: 3
    - lines_out:
      - L49
      sources_out:
      - S2
      min_fault_a: 341.55
      floor_a: 247.96
      blind: false
      sGroup: 3
    - lines_out:
      - L910
      sources_out:
      - S2
      min_fault_a: 341.1
      floor_a: 204.54
      blind: false
      sGroup: 3
    - lines_out:
      - L56
      sources_out:
      - S2
      min_fault_a: 338.68
      floor_a: 185.72
      blind: false
      sGroup: 3
    - lines_out:
      - L79
      sources_out:
      - S2
      min_fault_a: 338.14
      floor_a: 250.25
      blind: false
      sGroup: 3
    - lines_out:
      - L12
      sources_out:
      - S2
      min_fault_a: 323.88
      floor_a: 172.61
      blind: false
      sGroup: 4
    - lines_out:
      - L24
      sources_out:
      - S3
      min_fault_a: 291.56
      floor_a: 159.92
      blind: false
      sGroup: 4
    - lines_out:
      - L45
      sources_out:
      - S3
      min_fault_a: 258.28
      floor_a: 212.9
      blind: false
      sGroup: 5
    - lines_out:
      - L78
      sources_out:
      - S3
      min_fault_a: 237.38
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L611
      sources_out:
      - S3
      min_fault_a: 230.33
      floor_a: 178.87
      blind: false
      sGroup: 6
    - lines_out:
      - L47
      sources_out:
      - S3
      min_fault_a: 229.22
      floor_a: 291.12
      blind: true
      sGroup: 3
    - lines_out:
      - L1314
      sources_out:
      - S3
      min_fault_a: 229.21
      floor_a: 185.04
      blind: false
      sGroup: 6
    - lines_out:
      - L1011
      sources_out:
      - S3
      min_fault_a: 227.8
      floor_a: 182.77
      blind: false
      sGroup: 6
    - lines_out:
      - L914
      sources_out:
      - S3
      min_fault_a: 225.42
      floor_a: 223.55
      blind: true
      sGroup: 10
    - lines_out:
      - L613
      sources_out:
      - S3
      min_fault_a: 224.89
      floor_a: 175.59
      blind: false
      sGroup: 6
    - lines_out:
      - L49
      sources_out:
      - S3
      min_fault_a: 224.58
      floor_a: 259.03
      blind: true
      sGroup: 13
    - lines_out:
      - L910
      sources_out:
      - S3
      min_fault_a: 223.52
      floor_a: 223.24
      blind: true
      sGroup: 10
    - lines_out:
      - L612
      sources_out:
      - S3
      min_fault_a: 223.14
      floor_a: 168.07
      blind: false
      sGroup: 6
    - lines_out:
      - L1213
      sources_out:
      - S3
      min_fault_a: 222.8
      floor_a: 167.03
      blind: false
      sGroup: 6
    - lines_out:
      - L56
      sources_out:
      - S3
      min_fault_a: 222.55
      floor_a: 138.65
      blind: false
      sGroup: 6
    - lines_out: []
      sources_out:
      - S3
      min_fault_a: 222.29
      floor_a: 249.97
      blind: true
      sGroup: 11
    - lines_out:
      - L79
      sources_out:
      - S3
      min_fault_a: 219.62
      floor_a: 250.74
      blind: true
      sGroup: 12
    - lines_out:
      - L15
      sources_out:
      - S3
      min_fault_a: 206.92
      floor_a: 96.72
      blind: false
      sGroup: 6
    - lines_out:
      - L25
      sources_out:
      - S3
      min_fault_a: 197.38
      floor_a: 115.47
      blind: false
      sGroup: 7
    - lines_out:
      - L12
      sources_out:
      - S3
      min_fault_a: 129.76
      floor_a: 50.0
      blind: false
      sGroup: 8
    - lines_out:
      - L23
      sources_out:
      - S3
      min_fault_a: 26.08
      floor_a: 50.0
      blind: true
      sGroup: 9
  R42:
    relay: R42
    width_a: 55.0
    groups:
    - sGroup: 1
      lower_a: 529.85
      upper_a: 584.85
      StrVal: 264.93
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 2
      lower_a: 419.85
      upper_a: 474.85
      StrVal: 209.93
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 3
      lower_a: 364.85
      upper_a: 419.85
      StrVal: 253.31
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 4
      lower_a: 309.85
      upper_a: 364.85
      StrVal: 245.41
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 5
      lower_a: 254.85
      upper_a: 309.85
      StrVal: 238.49
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 6
      lower_a: 199.85
      upper_a: 254.85
      StrVal: 99.93
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 7
      lower_a: 144.85
      upper_a: 199.85
      StrVal: 72.43
      TmMult: 0.025
      curve: standard inverse/IEC
    selection:
    - lines_out:
      - L23
      sources_out:
      - S2
      min_fault_a: 584.85
      floor_a: 50.0
      blind: false
      sGroup: 1
    - lines_out:
      - L23
      sources_out: []
      min_fault_a: 563.17
      floor_a: 50.0
      blind: false
      sGroup: 1
    - lines_out:
      - L23
      sources_out:
      - S8
      min_fault_a: 472.25
      floor_a: 50.0
      blind: false
      sGroup: 2
    - lines_out:
      - L23
      sources_out:
      - S1
      min_fault_a: 450.49
      floor_a: 130.88
      blind: false
      sGroup: 2
    - lines_out:
      - L25
      sources_out:
      - S2
      min_fault_a: 443.18
      floor_a: 50.0
      blind: false
      sGroup: 2
    - lines_out:
      - L25
      sources_out:
      - S3
      min_fault_a: 438.58
      floor_a: 50.0
      blind: false
      sGroup: 2
    - lines_out:
      - L25
      sources_out: []
      min_fault_a: 411.92
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out:
      - L23
      sources_out:
      - S6
      min_fault_a: 393.23
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out:
      - L25
      sources_out:
      - S8
      min_fault_a: 389.03
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out:
      - L34
      sources_out:
      - S3
      min_fault_a: 386.64
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out:
      - L34
      sources_out:
      - S2
      min_fault_a: 379.3
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out:
      - L23
      sources_out:
      - S3
      min_fault_a: 378.72
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out:
      - L12
      sources_out:
      - S2
      min_fault_a: 367.71
      floor_a: 253.31
      blind: false
      sGroup: 3
    - lines_out:
      - L56
      sources_out:
      - S2
      min_fault_a: 361.53
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L79
      sources_out:
      - S2
      min_fault_a: 361.4
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L47
      sources_out:
      - S2
      min_fault_a: 359.76
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L34
      sources_out: []
      min_fault_a: 357.73
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out: []
      sources_out:
      - S2
      min_fault_a: 349.93
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L1213
      sources_out:
      - S2
      min_fault_a: 349.31
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L612
      sources_out:
      - S2
      min_fault_a: 347.94
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L613
      sources_out:
      - S2
      min_fault_a: 346.63
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L56
      sources_out: []
      min_fault_a: 344.61
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L79
      sources_out: []
      min_fault_a: 343.76
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L47
      sources_out: []
      min_fault_a: 343.53
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L56
      sources_out:
      - S8
      min_fault_a: 339.49
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L1011
      sources_out:
      - S2
      min_fault_a: 339.38
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L611
      sources_out:
      - S2
      min_fault_a: 338.78
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L1314
      sources_out:
      - S2
      min_fault_a: 337.89
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L45
      sources_out:
      - S2
      min_fault_a: 335.91
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L914
      sources_out:
      - S2
      min_fault_a: 335.01
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L910
      sources_out:
      - S2
      min_fault_a: 334.23
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out: []
      sources_out: []
      min_fault_a: 330.75
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L1213
      sources_out: []
      min_fault_a: 330.43
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L612
      sources_out: []
      min_fault_a: 328.78
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L49
      sources_out:
      - S2
      min_fault_a: 328.02
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L78
      sources_out:
      - S2
      min_fault_a: 327.97
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L613
      sources_out: []
      min_fault_a: 327.84
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L12
      sources_out: []
      min_fault_a: 326.51
      floor_a: 245.41
      blind: false
      sGroup: 4
    - lines_out:
      - L45
      sources_out: []
      min_fault_a: 326.5
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L1011
      sources_out: []
      min_fault_a: 322.79
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L611
      sources_out: []
      min_fault_a: 320.06
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L45
      sources_out:
      - S1
      min_fault_a: 319.62
      floor_a: 94.94
      blind: false
      sGroup: 4
    - lines_out:
      - L1314
      sources_out: []
      min_fault_a: 319.39
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L910
      sources_out: []
      min_fault_a: 317.42
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L12
      sources_out:
      - S8
      min_fault_a: 317.12
      floor_a: 209.21
      blind: false
      sGroup: 4
    - lines_out:
      - L914
      sources_out: []
      min_fault_a: 316.57
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L25
      sources_out:
      - S1
      min_fault_a: 316.17
      floor_a: 160.78
      blind: false
      sGroup: 4
    - lines_out:
      - L78
      sources_out: []
      min_fault_a: 309.84
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L78
      sources_out:
      - S8
      min_fault_a: 309.84
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out: []
      sources_out:
      - S8
      min_fault_a: 309.84
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L1213
      sources_out:
      - S8
      min_fault_a: 309.15
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L49
      sources_out: []
      min_fault_a: 309.14
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L612
      sources_out:
      - S8
      min_fault_a: 309.14
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L613
      sources_out:
      - S8
      min_fault_a: 309.01
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L47
      sources_out:
      - S3
      min_fault_a: 307.82
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L34
      sources_out:
      - S8
      min_fault_a: 307.05
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L49
      sources_out:
      - S8
      min_fault_a: 302.66
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L611
      sources_out:
      - S8
      min_fault_a: 301.07
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L15
      sources_out:
      - S2
      min_fault_a: 299.96
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L15
      sources_out: []
      min_fault_a: 299.02
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L12
      sources_out:
      - S1
      min_fault_a: 298.5
      floor_a: 178.96
      blind: false
      sGroup: 5
    - lines_out:
      - L15
      sources_out:
      - S1
      min_fault_a: 298.5
      floor_a: 100.53
      blind: false
      sGroup: 5
    - lines_out:
      - L56
      sources_out:
      - S3
      min_fault_a: 298.42
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L12
      sources_out:
      - S3
      min_fault_a: 298.36
      floor_a: 238.49
      blind: false
      sGroup: 5
    - lines_out:
      - L1011
      sources_out:
      - S8
      min_fault_a: 297.8
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L1314
      sources_out:
      - S8
      min_fault_a: 295.23
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L79
      sources_out:
      - S1
      min_fault_a: 294.85
      floor_a: 79.75
      blind: false
      sGroup: 5
    - lines_out:
      - L47
      sources_out:
      - S8
      min_fault_a: 294.13
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L79
      sources_out:
      - S8
      min_fault_a: 287.92
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L79
      sources_out:
      - S3
      min_fault_a: 287.25
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L910
      sources_out:
      - S8
      min_fault_a: 286.86
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L914
      sources_out:
      - S8
      min_fault_a: 286.19
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out: []
      sources_out:
      - S1
      min_fault_a: 285.83
      floor_a: 155.06
      blind: false
      sGroup: 5
    - lines_out:
      - L25
      sources_out:
      - S6
      min_fault_a: 285.69
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L1213
      sources_out:
      - S1
      min_fault_a: 285.34
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L612
      sources_out:
      - S1
      min_fault_a: 284.11
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L613
      sources_out:
      - S1
      min_fault_a: 282.62
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L1011
      sources_out:
      - S1
      min_fault_a: 278.26
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L1314
      sources_out:
      - S1
      min_fault_a: 277.12
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L611
      sources_out:
      - S1
      min_fault_a: 276.67
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L910
      sources_out:
      - S1
      min_fault_a: 276.59
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L914
      sources_out:
      - S1
      min_fault_a: 275.49
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out: []
      sources_out:
      - S3
      min_fault_a: 275.22
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L1213
      sources_out:
      - S3
      min_fault_a: 273.08
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L612
      sources_out:
      - S3
      min_fault_a: 272.98
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L613
      sources_out:
      - S3
      min_fault_a: 272.78
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L78
      sources_out:
      - S3
      min_fault_a: 272.05
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L45
      sources_out:
      - S8
      min_fault_a: 270.48
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L56
      sources_out:
      - S1
      min_fault_a: 268.64
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L79
      sources_out:
      - S6
      min_fault_a: 268.39
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L49
      sources_out:
      - S1
      min_fault_a: 264.96
      floor_a: 53.07
      blind: false
      sGroup: 5
    - lines_out:
      - L611
      sources_out:
      - S3
      min_fault_a: 264.5
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L1011
      sources_out:
      - S3
      min_fault_a: 261.66
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L49
      sources_out:
      - S3
      min_fault_a: 259.66
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L1314
      sources_out:
      - S3
      min_fault_a: 259.53
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L47
      sources_out:
      - S6
      min_fault_a: 258.03
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L12
      sources_out:
      - S6
      min_fault_a: 257.99
      floor_a: 135.59
      blind: false
      sGroup: 5
    - lines_out:
      - L47
      sources_out:
      - S1
      min_fault_a: 256.68
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L910
      sources_out:
      - S3
      min_fault_a: 254.28
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L914
      sources_out:
      - S3
      min_fault_a: 253.01
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L34
      sources_out:
      - S1
      min_fault_a: 251.48
      floor_a: 89.62
      blind: false
      sGroup: 6
    - lines_out:
      - L1314
      sources_out:
      - S6
      min_fault_a: 243.06
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L1011
      sources_out:
      - S6
      min_fault_a: 242.43
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L914
      sources_out:
      - S6
      min_fault_a: 242.28
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L15
      sources_out:
      - S8
      min_fault_a: 242.19
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L910
      sources_out:
      - S6
      min_fault_a: 239.8
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L1213
      sources_out:
      - S6
      min_fault_a: 237.98
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out: []
      sources_out:
      - S6
      min_fault_a: 237.62
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L613
      sources_out:
      - S6
      min_fault_a: 236.4
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L612
      sources_out:
      - S6
      min_fault_a: 236.38
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L611
      sources_out:
      - S6
      min_fault_a: 235.77
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L45
      sources_out:
      - S3
      min_fault_a: 235.51
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L78
      sources_out:
      - S1
      min_fault_a: 229.28
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L49
      sources_out:
      - S6
      min_fault_a: 225.21
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L45
      sources_out:
      - S6
      min_fault_a: 222.31
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L78
      sources_out:
      - S6
      min_fault_a: 209.44
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L15
      sources_out:
      - S3
      min_fault_a: 206.74
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L56
      sources_out:
      - S6
      min_fault_a: 205.26
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L34
      sources_out:
      - S6
      min_fault_a: 195.1
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L15
      sources_out:
      - S6
      min_fault_a: 155.52
      floor_a: 50.0
      blind: false
      sGroup: 7
  R43:
    relay: R43
    width_a: 75.0
    groups:
    - sGroup: 1
      lower_a: 718.55
      upper_a: 793.55
      StrVal: 442.42
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 2
      lower_a: 568.55
      upper_a: 643.55
      StrVal: 400.21
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 3
      lower_a: 493.55
      upper_a: 568.55
      StrVal: 430.87
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 4
      lower_a: 418.55
      upper_a: 493.55
      StrVal: 209.28
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 5
      lower_a: 343.55
      upper_a: 418.55
      StrVal: 171.78
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 6
      lower_a: 268.55
      upper_a: 343.55
      StrVal: 141.61
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 7
      lower_a: 193.55
      upper_a: 268.55
      StrVal: 96.78
      TmMult: 0.025
      curve: standard inverse/IEC
    selection:
    - lines_out:
      - L23
      sources_out:
      - S3
      min_fault_a: 793.55
      floor_a: 442.42
      blind: false
      sGroup: 1
    - lines_out:
      - L23
      sources_out: []
      min_fault_a: 578.07
      floor_a: 400.21
      blind: false
      sGroup: 2
    - lines_out:
      - L24
      sources_out:
      - S3
      min_fault_a: 567.46
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out:
      - L23
      sources_out:
      - S2
      min_fault_a: 558.85
      floor_a: 430.87
      blind: false
      sGroup: 3
    - lines_out:
      - L23
      sources_out:
      - S1
      min_fault_a: 547.55
      floor_a: 154.63
      blind: false
      sGroup: 3
    - lines_out:
      - L47
      sources_out:
      - S3
      min_fault_a: 544.67
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out:
      - L23
      sources_out:
      - S8
      min_fault_a: 543.24
      floor_a: 403.04
      blind: false
      sGroup: 3
    - lines_out:
      - L23
      sources_out:
      - S6
      min_fault_a: 533.29
      floor_a: 407.7
      blind: false
      sGroup: 3
    - lines_out:
      - L25
      sources_out:
      - S3
      min_fault_a: 531.06
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out:
      - L25
      sources_out:
      - S2
      min_fault_a: 525.46
      floor_a: 85.39
      blind: false
      sGroup: 3
    - lines_out:
      - L56
      sources_out:
      - S2
      min_fault_a: 523.22
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out: []
      sources_out:
      - S2
      min_fault_a: 520.65
      floor_a: 134.55
      blind: false
      sGroup: 3
    - lines_out:
      - L1213
      sources_out:
      - S2
      min_fault_a: 519.88
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out:
      - L612
      sources_out:
      - S2
      min_fault_a: 519.63
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out:
      - L613
      sources_out:
      - S2
      min_fault_a: 518.39
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out:
      - L24
      sources_out:
      - S2
      min_fault_a: 515.52
      floor_a: 50.11
      blind: false
      sGroup: 3
    - lines_out:
      - L611
      sources_out:
      - S2
      min_fault_a: 512.49
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out:
      - L78
      sources_out:
      - S3
      min_fault_a: 511.99
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out:
      - L1011
      sources_out:
      - S2
      min_fault_a: 511.27
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out:
      - L1314
      sources_out:
      - S2
      min_fault_a: 509.3
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out:
      - L56
      sources_out:
      - S3
      min_fault_a: 507.91
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out: []
      sources_out:
      - S3
      min_fault_a: 507.6
      floor_a: 144.31
      blind: false
      sGroup: 3
    - lines_out:
      - L910
      sources_out:
      - S2
      min_fault_a: 507.3
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out:
      - L914
      sources_out:
      - S2
      min_fault_a: 505.93
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out:
      - L1213
      sources_out:
      - S3
      min_fault_a: 505.73
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out:
      - L612
      sources_out:
      - S3
      min_fault_a: 505.33
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out:
      - L613
      sources_out:
      - S3
      min_fault_a: 504.15
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out:
      - L49
      sources_out:
      - S2
      min_fault_a: 500.23
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out:
      - L611
      sources_out:
      - S3
      min_fault_a: 498.57
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out:
      - L79
      sources_out:
      - S3
      min_fault_a: 498.17
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out:
      - L49
      sources_out:
      - S3
      min_fault_a: 495.43
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out:
      - L25
      sources_out: []
      min_fault_a: 494.41
      floor_a: 84.05
      blind: false
      sGroup: 3
    - lines_out:
      - L1011
      sources_out:
      - S3
      min_fault_a: 492.85
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L1314
      sources_out:
      - S3
      min_fault_a: 489.33
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L24
      sources_out: []
      min_fault_a: 484.22
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L910
      sources_out:
      - S3
      min_fault_a: 478.13
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L914
      sources_out:
      - S3
      min_fault_a: 477.77
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L45
      sources_out:
      - S2
      min_fault_a: 469.9
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L47
      sources_out:
      - S2
      min_fault_a: 469.4
      floor_a: 75.94
      blind: false
      sGroup: 4
    - lines_out:
      - L78
      sources_out:
      - S2
      min_fault_a: 454.57
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L47
      sources_out: []
      min_fault_a: 447.74
      floor_a: 61.39
      blind: false
      sGroup: 4
    - lines_out:
      - L15
      sources_out:
      - S2
      min_fault_a: 444.24
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L12
      sources_out:
      - S3
      min_fault_a: 441.17
      floor_a: 115.31
      blind: false
      sGroup: 4
    - lines_out:
      - L12
      sources_out:
      - S2
      min_fault_a: 440.22
      floor_a: 148.91
      blind: false
      sGroup: 4
    - lines_out:
      - L45
      sources_out:
      - S3
      min_fault_a: 438.11
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L15
      sources_out:
      - S3
      min_fault_a: 434.3
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L56
      sources_out:
      - S8
      min_fault_a: 426.49
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L79
      sources_out:
      - S2
      min_fault_a: 423.27
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L25
      sources_out:
      - S8
      min_fault_a: 421.35
      floor_a: 79.36
      blind: false
      sGroup: 4
    - lines_out:
      - L47
      sources_out:
      - S8
      min_fault_a: 417.18
      floor_a: 61.24
      blind: false
      sGroup: 5
    - lines_out:
      - L78
      sources_out: []
      min_fault_a: 415.23
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L78
      sources_out:
      - S8
      min_fault_a: 415.23
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out: []
      sources_out:
      - S8
      min_fault_a: 415.23
      floor_a: 102.54
      blind: false
      sGroup: 5
    - lines_out:
      - L613
      sources_out:
      - S8
      min_fault_a: 414.86
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L1213
      sources_out:
      - S8
      min_fault_a: 414.55
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L612
      sources_out:
      - S8
      min_fault_a: 413.92
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L56
      sources_out: []
      min_fault_a: 413.5
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out: []
      sources_out: []
      min_fault_a: 411.05
      floor_a: 134.93
      blind: false
      sGroup: 5
    - lines_out:
      - L1213
      sources_out: []
      min_fault_a: 410.59
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L611
      sources_out:
      - S8
      min_fault_a: 409.82
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L613
      sources_out: []
      min_fault_a: 409.05
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L612
      sources_out: []
      min_fault_a: 408.91
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L49
      sources_out:
      - S8
      min_fault_a: 407.11
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L1011
      sources_out:
      - S8
      min_fault_a: 403.77
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L611
      sources_out: []
      min_fault_a: 403.57
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L79
      sources_out: []
      min_fault_a: 401.7
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L1314
      sources_out:
      - S8
      min_fault_a: 400.77
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L49
      sources_out: []
      min_fault_a: 400.59
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L1011
      sources_out: []
      min_fault_a: 396.31
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L24
      sources_out:
      - S8
      min_fault_a: 395.08
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L1314
      sources_out: []
      min_fault_a: 392.68
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L910
      sources_out:
      - S8
      min_fault_a: 389.6
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L914
      sources_out:
      - S8
      min_fault_a: 389.48
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L47
      sources_out:
      - S6
      min_fault_a: 386.17
      floor_a: 66.38
      blind: false
      sGroup: 5
    - lines_out:
      - L910
      sources_out: []
      min_fault_a: 381.55
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L914
      sources_out: []
      min_fault_a: 381.02
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L79
      sources_out:
      - S8
      min_fault_a: 372.69
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L24
      sources_out:
      - S1
      min_fault_a: 359.93
      floor_a: 63.65
      blind: false
      sGroup: 5
    - lines_out:
      - L45
      sources_out:
      - S8
      min_fault_a: 358.98
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L15
      sources_out: []
      min_fault_a: 357.45
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L45
      sources_out: []
      min_fault_a: 352.89
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L15
      sources_out:
      - S8
      min_fault_a: 348.18
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L79
      sources_out:
      - S6
      min_fault_a: 340.8
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L12
      sources_out:
      - S8
      min_fault_a: 339.96
      floor_a: 118.07
      blind: false
      sGroup: 6
    - lines_out:
      - L12
      sources_out: []
      min_fault_a: 338.02
      floor_a: 141.61
      blind: false
      sGroup: 6
    - lines_out:
      - L78
      sources_out:
      - S6
      min_fault_a: 335.75
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out: []
      sources_out:
      - S6
      min_fault_a: 332.09
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L1213
      sources_out:
      - S6
      min_fault_a: 331.77
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L613
      sources_out:
      - S6
      min_fault_a: 331.53
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L611
      sources_out:
      - S6
      min_fault_a: 330.25
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L612
      sources_out:
      - S6
      min_fault_a: 329.82
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L1011
      sources_out:
      - S6
      min_fault_a: 327.89
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L1314
      sources_out:
      - S6
      min_fault_a: 327.41
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L25
      sources_out:
      - S6
      min_fault_a: 326.27
      floor_a: 73.38
      blind: false
      sGroup: 6
    - lines_out:
      - L49
      sources_out:
      - S6
      min_fault_a: 322.97
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L914
      sources_out:
      - S6
      min_fault_a: 318.7
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L910
      sources_out:
      - S6
      min_fault_a: 318.3
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L56
      sources_out:
      - S6
      min_fault_a: 314.91
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L24
      sources_out:
      - S6
      min_fault_a: 310.87
      floor_a: 52.6
      blind: false
      sGroup: 6
    - lines_out:
      - L25
      sources_out:
      - S1
      min_fault_a: 304.95
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L79
      sources_out:
      - S1
      min_fault_a: 303.0
      floor_a: 69.17
      blind: false
      sGroup: 6
    - lines_out:
      - L12
      sources_out:
      - S1
      min_fault_a: 299.03
      floor_a: 59.02
      blind: false
      sGroup: 6
    - lines_out:
      - L15
      sources_out:
      - S1
      min_fault_a: 299.03
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out: []
      sources_out:
      - S1
      min_fault_a: 296.48
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L1213
      sources_out:
      - S1
      min_fault_a: 296.36
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L612
      sources_out:
      - S1
      min_fault_a: 295.55
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L613
      sources_out:
      - S1
      min_fault_a: 295.38
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L611
      sources_out:
      - S1
      min_fault_a: 291.84
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L1011
      sources_out:
      - S1
      min_fault_a: 287.68
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L45
      sources_out:
      - S1
      min_fault_a: 287.47
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L1314
      sources_out:
      - S1
      min_fault_a: 286.41
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L47
      sources_out:
      - S1
      min_fault_a: 279.28
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L910
      sources_out:
      - S1
      min_fault_a: 278.86
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L914
      sources_out:
      - S1
      min_fault_a: 278.74
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L56
      sources_out:
      - S1
      min_fault_a: 274.82
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L45
      sources_out:
      - S6
      min_fault_a: 273.65
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L12
      sources_out:
      - S6
      min_fault_a: 271.6
      floor_a: 58.45
      blind: false
      sGroup: 6
    - lines_out:
      - L49
      sources_out:
      - S1
      min_fault_a: 268.68
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L15
      sources_out:
      - S6
      min_fault_a: 251.4
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L78
      sources_out:
      - S1
      min_fault_a: 236.3
      floor_a: 50.0
      blind: false
      sGroup: 7
  R45:
    relay: R45
    width_a: 55.0
    groups:
    - sGroup: 1
      lower_a: 508.98
      upper_a: 563.98
      StrVal: 254.49
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 2
      lower_a: 453.98
      upper_a: 508.98
      StrVal: 226.99
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 3
      lower_a: 398.98
      upper_a: 453.98
      StrVal: 333.15
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 4
      lower_a: 343.98
      upper_a: 398.98
      StrVal: 271.87
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 5
      lower_a: 288.98
      upper_a: 343.98
      StrVal: 144.49
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 6
      lower_a: 233.98
      upper_a: 288.98
      StrVal: 116.99
      TmMult: 0.025
      curve: standard inverse/IEC
    selection:
    - lines_out:
      - L25
      sources_out: []
      min_fault_a: 563.98
      floor_a: 73.13
      blind: false
      sGroup: 1
    - lines_out:
      - L25
      sources_out:
      - S8
      min_fault_a: 509.62
      floor_a: 50.0
      blind: false
      sGroup: 1
    - lines_out:
      - L25
      sources_out:
      - S2
      min_fault_a: 499.55
      floor_a: 50.0
      blind: false
      sGroup: 2
    - lines_out:
      - L56
      sources_out:
      - S2
      min_fault_a: 496.07
      floor_a: 50.0
      blind: false
      sGroup: 2
    - lines_out:
      - L25
      sources_out:
      - S6
      min_fault_a: 493.98
      floor_a: 50.0
      blind: false
      sGroup: 2
    - lines_out:
      - L56
      sources_out: []
      min_fault_a: 481.86
      floor_a: 50.0
      blind: false
      sGroup: 2
    - lines_out:
      - L25
      sources_out:
      - S1
      min_fault_a: 469.64
      floor_a: 158.79
      blind: false
      sGroup: 2
    - lines_out:
      - L25
      sources_out:
      - S3
      min_fault_a: 452.63
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out:
      - L56
      sources_out:
      - S8
      min_fault_a: 448.84
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out:
      - L23
      sources_out: []
      min_fault_a: 433.83
      floor_a: 55.41
      blind: false
      sGroup: 3
    - lines_out:
      - L23
      sources_out:
      - S2
      min_fault_a: 431.16
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out:
      - L79
      sources_out: []
      min_fault_a: 419.49
      floor_a: 67.95
      blind: false
      sGroup: 3
    - lines_out:
      - L15
      sources_out:
      - S2
      min_fault_a: 412.14
      floor_a: 290.75
      blind: false
      sGroup: 3
    - lines_out:
      - L79
      sources_out:
      - S2
      min_fault_a: 408.57
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out:
      - L15
      sources_out: []
      min_fault_a: 407.4
      floor_a: 333.15
      blind: false
      sGroup: 3
    - lines_out:
      - L24
      sources_out: []
      min_fault_a: 407.02
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out:
      - L914
      sources_out: []
      min_fault_a: 404.58
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out:
      - L910
      sources_out: []
      min_fault_a: 404.35
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out:
      - L1011
      sources_out: []
      min_fault_a: 400.2
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out:
      - L1314
      sources_out: []
      min_fault_a: 399.82
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out: []
      sources_out: []
      min_fault_a: 399.23
      floor_a: 66.13
      blind: false
      sGroup: 3
    - lines_out:
      - L1213
      sources_out: []
      min_fault_a: 398.99
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out:
      - L613
      sources_out: []
      min_fault_a: 395.97
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L612
      sources_out: []
      min_fault_a: 395.73
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L56
      sources_out:
      - S1
      min_fault_a: 395.39
      floor_a: 189.09
      blind: false
      sGroup: 4
    - lines_out:
      - L12
      sources_out: []
      min_fault_a: 393.91
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L15
      sources_out:
      - S1
      min_fault_a: 393.88
      floor_a: 198.24
      blind: false
      sGroup: 4
    - lines_out:
      - L12
      sources_out:
      - S1
      min_fault_a: 393.87
      floor_a: 86.2
      blind: false
      sGroup: 4
    - lines_out:
      - L23
      sources_out:
      - S1
      min_fault_a: 393.51
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L914
      sources_out:
      - S2
      min_fault_a: 393.29
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L910
      sources_out:
      - S2
      min_fault_a: 392.79
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L1314
      sources_out:
      - S2
      min_fault_a: 392.11
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L1011
      sources_out:
      - S2
      min_fault_a: 391.2
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L49
      sources_out: []
      min_fault_a: 391.12
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out: []
      sources_out:
      - S2
      min_fault_a: 390.93
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L1213
      sources_out:
      - S2
      min_fault_a: 390.63
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L24
      sources_out:
      - S1
      min_fault_a: 389.88
      floor_a: 72.93
      blind: false
      sGroup: 4
    - lines_out:
      - L613
      sources_out:
      - S2
      min_fault_a: 388.64
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L24
      sources_out:
      - S2
      min_fault_a: 388.53
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L611
      sources_out: []
      min_fault_a: 387.75
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L612
      sources_out:
      - S2
      min_fault_a: 387.29
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L56
      sources_out:
      - S3
      min_fault_a: 386.07
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L79
      sources_out:
      - S6
      min_fault_a: 383.21
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L49
      sources_out:
      - S2
      min_fault_a: 382.65
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L23
      sources_out:
      - S8
      min_fault_a: 382.42
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L611
      sources_out:
      - S2
      min_fault_a: 378.63
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L79
      sources_out:
      - S1
      min_fault_a: 377.83
      floor_a: 91.32
      blind: false
      sGroup: 4
    - lines_out:
      - L15
      sources_out:
      - S6
      min_fault_a: 373.49
      floor_a: 246.21
      blind: false
      sGroup: 4
    - lines_out:
      - L15
      sources_out:
      - S8
      min_fault_a: 368.22
      floor_a: 271.87
      blind: false
      sGroup: 4
    - lines_out:
      - L910
      sources_out:
      - S1
      min_fault_a: 361.62
      floor_a: 61.43
      blind: false
      sGroup: 4
    - lines_out:
      - L47
      sources_out: []
      min_fault_a: 360.86
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L914
      sources_out:
      - S1
      min_fault_a: 360.85
      floor_a: 59.0
      blind: false
      sGroup: 4
    - lines_out:
      - L914
      sources_out:
      - S6
      min_fault_a: 360.65
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L23
      sources_out:
      - S6
      min_fault_a: 358.92
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L1213
      sources_out:
      - S1
      min_fault_a: 357.17
      floor_a: 50.43
      blind: false
      sGroup: 4
    - lines_out:
      - L79
      sources_out:
      - S8
      min_fault_a: 356.52
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L910
      sources_out:
      - S6
      min_fault_a: 356.51
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out: []
      sources_out:
      - S1
      min_fault_a: 356.51
      floor_a: 119.37
      blind: false
      sGroup: 4
    - lines_out:
      - L1314
      sources_out:
      - S6
      min_fault_a: 354.64
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L612
      sources_out:
      - S1
      min_fault_a: 354.27
      floor_a: 61.51
      blind: false
      sGroup: 4
    - lines_out:
      - L1011
      sources_out:
      - S1
      min_fault_a: 353.8
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L1314
      sources_out:
      - S1
      min_fault_a: 352.76
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L613
      sources_out:
      - S1
      min_fault_a: 352.42
      floor_a: 54.42
      blind: false
      sGroup: 4
    - lines_out:
      - L1011
      sources_out:
      - S6
      min_fault_a: 351.18
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L910
      sources_out:
      - S8
      min_fault_a: 350.11
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L78
      sources_out: []
      min_fault_a: 349.97
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L78
      sources_out:
      - S8
      min_fault_a: 349.97
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out: []
      sources_out:
      - S8
      min_fault_a: 349.97
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L914
      sources_out:
      - S8
      min_fault_a: 349.59
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L1213
      sources_out:
      - S8
      min_fault_a: 349.22
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L15
      sources_out:
      - S3
      min_fault_a: 347.04
      floor_a: 246.31
      blind: false
      sGroup: 4
    - lines_out:
      - L1011
      sources_out:
      - S8
      min_fault_a: 346.69
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L612
      sources_out:
      - S8
      min_fault_a: 346.13
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L49
      sources_out:
      - S8
      min_fault_a: 346.08
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L1314
      sources_out:
      - S8
      min_fault_a: 346.06
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L49
      sources_out:
      - S1
      min_fault_a: 345.81
      floor_a: 66.83
      blind: false
      sGroup: 4
    - lines_out:
      - L613
      sources_out:
      - S8
      min_fault_a: 345.76
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L34
      sources_out: []
      min_fault_a: 343.16
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L47
      sources_out:
      - S2
      min_fault_a: 339.7
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L611
      sources_out:
      - S1
      min_fault_a: 339.12
      floor_a: 50.13
      blind: false
      sGroup: 5
    - lines_out:
      - L12
      sources_out:
      - S2
      min_fault_a: 338.76
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L49
      sources_out:
      - S6
      min_fault_a: 336.87
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L611
      sources_out:
      - S8
      min_fault_a: 335.57
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L611
      sources_out:
      - S6
      min_fault_a: 335.14
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L79
      sources_out:
      - S3
      min_fault_a: 334.59
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L1213
      sources_out:
      - S6
      min_fault_a: 334.23
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L47
      sources_out:
      - S8
      min_fault_a: 333.9
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L78
      sources_out:
      - S2
      min_fault_a: 333.28
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L613
      sources_out:
      - S6
      min_fault_a: 332.74
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L47
      sources_out:
      - S6
      min_fault_a: 331.68
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L24
      sources_out:
      - S8
      min_fault_a: 331.55
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out: []
      sources_out:
      - S6
      min_fault_a: 331.39
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L612
      sources_out:
      - S6
      min_fault_a: 331.13
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L34
      sources_out:
      - S2
      min_fault_a: 330.79
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L12
      sources_out:
      - S8
      min_fault_a: 328.92
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L56
      sources_out:
      - S6
      min_fault_a: 326.41
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L914
      sources_out:
      - S3
      min_fault_a: 317.92
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L910
      sources_out:
      - S3
      min_fault_a: 317.74
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out: []
      sources_out:
      - S3
      min_fault_a: 317.27
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L1213
      sources_out:
      - S3
      min_fault_a: 316.85
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L613
      sources_out:
      - S3
      min_fault_a: 314.33
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L1011
      sources_out:
      - S3
      min_fault_a: 314.09
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L612
      sources_out:
      - S3
      min_fault_a: 313.92
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L1314
      sources_out:
      - S3
      min_fault_a: 313.0
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L49
      sources_out:
      - S3
      min_fault_a: 307.62
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L34
      sources_out:
      - S3
      min_fault_a: 305.53
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L611
      sources_out:
      - S3
      min_fault_a: 304.29
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L24
      sources_out:
      - S6
      min_fault_a: 302.77
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L23
      sources_out:
      - S3
      min_fault_a: 302.07
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L47
      sources_out:
      - S1
      min_fault_a: 300.62
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L34
      sources_out:
      - S1
      min_fault_a: 298.76
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L24
      sources_out:
      - S3
      min_fault_a: 297.75
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L78
      sources_out:
      - S1
      min_fault_a: 297.05
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L12
      sources_out:
      - S6
      min_fault_a: 296.55
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L47
      sources_out:
      - S3
      min_fault_a: 294.39
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L34
      sources_out:
      - S8
      min_fault_a: 290.06
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L78
      sources_out:
      - S6
      min_fault_a: 288.38
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L78
      sources_out:
      - S3
      min_fault_a: 271.66
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L34
      sources_out:
      - S6
      min_fault_a: 266.22
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L12
      sources_out:
      - S3
      min_fault_a: 265.24
      floor_a: 50.0
      blind: false
      sGroup: 6
  R47:
    relay: R47
    width_a: 100.0
    groups:
    - sGroup: 1
      lower_a: 908.13
      upper_a: 1008.13
      StrVal: 856.32
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 2
      lower_a: 808.13
      upper_a: 908.13
      StrVal: 697.52
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 3
      lower_a: 708.13
      upper_a: 808.13
      StrVal: 691.48
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 4
      lower_a: 608.13
      upper_a: 708.13
      StrVal: 586.67
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 5
      lower_a: 508.13
      upper_a: 608.13
      StrVal: 404.0
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 6
      lower_a: 408.13
      upper_a: 508.13
      StrVal: 204.07
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 7
      lower_a: 620.43
      upper_a: 720.43
      StrVal: 620.43
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 8
      lower_a: 621.52
      upper_a: 721.52
      StrVal: 621.52
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 9
      lower_a: 712.93
      upper_a: 812.93
      StrVal: 712.93
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 10
      lower_a: 864.25
      upper_a: 964.25
      StrVal: 864.25
      TmMult: 0.025
      curve: standard inverse/IEC
    selection:
    - lines_out:
      - L79
      sources_out:
      - S8
      min_fault_a: 1008.13
      floor_a: 827.43
      blind: false
      sGroup: 1
    - lines_out:
      - L79
      sources_out:
      - S3
      min_fault_a: 984.31
      floor_a: 856.32
      blind: false
      sGroup: 1
    - lines_out:
      - L79
      sources_out: []
      min_fault_a: 908.28
      floor_a: 794.65
      blind: false
      sGroup: 1
    - lines_out:
      - L79
      sources_out:
      - S2
      min_fault_a: 894.51
      floor_a: 824.63
      blind: true
      sGroup: 1
    - lines_out:
      - L49
      sources_out:
      - S6
      min_fault_a: 829.75
      floor_a: 697.52
      blind: false
      sGroup: 2
    - lines_out:
      - L79
      sources_out:
      - S6
      min_fault_a: 825.9
      floor_a: 864.25
      blind: true
      sGroup: 10
    - lines_out:
      - L56
      sources_out:
      - S6
      min_fault_a: 820.73
      floor_a: 432.61
      blind: false
      sGroup: 2
    - lines_out:
      - L49
      sources_out:
      - S8
      min_fault_a: 809.23
      floor_a: 678.51
      blind: false
      sGroup: 2
    - lines_out:
      - L78
      sources_out:
      - S6
      min_fault_a: 802.25
      floor_a: 296.45
      blind: false
      sGroup: 3
    - lines_out:
      - L34
      sources_out:
      - S6
      min_fault_a: 801.09
      floor_a: 391.42
      blind: false
      sGroup: 3
    - lines_out:
      - L611
      sources_out:
      - S8
      min_fault_a: 786.66
      floor_a: 481.38
      blind: false
      sGroup: 3
    - lines_out:
      - L34
      sources_out:
      - S8
      min_fault_a: 785.84
      floor_a: 397.27
      blind: false
      sGroup: 3
    - lines_out:
      - L56
      sources_out:
      - S8
      min_fault_a: 781.68
      floor_a: 460.34
      blind: false
      sGroup: 3
    - lines_out:
      - L23
      sources_out:
      - S8
      min_fault_a: 772.27
      floor_a: 220.3
      blind: false
      sGroup: 3
    - lines_out:
      - L1314
      sources_out:
      - S8
      min_fault_a: 770.9
      floor_a: 490.6
      blind: false
      sGroup: 3
    - lines_out:
      - L1011
      sources_out:
      - S8
      min_fault_a: 768.73
      floor_a: 493.8
      blind: false
      sGroup: 3
    - lines_out:
      - L25
      sources_out:
      - S8
      min_fault_a: 762.01
      floor_a: 247.06
      blind: false
      sGroup: 3
    - lines_out:
      - L25
      sources_out:
      - S6
      min_fault_a: 758.84
      floor_a: 268.76
      blind: false
      sGroup: 3
    - lines_out:
      - L23
      sources_out:
      - S6
      min_fault_a: 756.0
      floor_a: 225.92
      blind: false
      sGroup: 3
    - lines_out:
      - L613
      sources_out:
      - S8
      min_fault_a: 755.77
      floor_a: 467.54
      blind: false
      sGroup: 3
    - lines_out:
      - L914
      sources_out:
      - S8
      min_fault_a: 750.98
      floor_a: 589.31
      blind: false
      sGroup: 3
    - lines_out:
      - L78
      sources_out:
      - S2
      min_fault_a: 748.29
      floor_a: 141.09
      blind: false
      sGroup: 3
    - lines_out:
      - L611
      sources_out:
      - S6
      min_fault_a: 747.83
      floor_a: 531.72
      blind: false
      sGroup: 3
    - lines_out:
      - L612
      sources_out:
      - S8
      min_fault_a: 746.93
      floor_a: 463.62
      blind: false
      sGroup: 3
    - lines_out:
      - L49
      sources_out:
      - S2
      min_fault_a: 745.17
      floor_a: 689.79
      blind: false
      sGroup: 3
    - lines_out:
      - L23
      sources_out:
      - S2
      min_fault_a: 744.86
      floor_a: 222.85
      blind: false
      sGroup: 3
    - lines_out:
      - L1213
      sources_out:
      - S8
      min_fault_a: 743.94
      floor_a: 443.0
      blind: false
      sGroup: 3
    - lines_out:
      - L78
      sources_out: []
      min_fault_a: 742.48
      floor_a: 153.4
      blind: false
      sGroup: 3
    - lines_out:
      - L78
      sources_out:
      - S8
      min_fault_a: 742.48
      floor_a: 153.28
      blind: false
      sGroup: 3
    - lines_out: []
      sources_out:
      - S8
      min_fault_a: 742.48
      floor_a: 542.64
      blind: false
      sGroup: 3
    - lines_out:
      - L910
      sources_out:
      - S8
      min_fault_a: 742.21
      floor_a: 588.65
      blind: false
      sGroup: 3
    - lines_out:
      - L79
      sources_out:
      - S1
      min_fault_a: 740.54
      floor_a: 428.82
      blind: false
      sGroup: 3
    - lines_out:
      - L613
      sources_out:
      - S6
      min_fault_a: 740.42
      floor_a: 520.25
      blind: false
      sGroup: 3
    - lines_out:
      - L49
      sources_out: []
      min_fault_a: 739.55
      floor_a: 691.48
      blind: false
      sGroup: 3
    - lines_out:
      - L612
      sources_out:
      - S6
      min_fault_a: 738.63
      floor_a: 503.23
      blind: false
      sGroup: 3
    - lines_out: []
      sources_out:
      - S6
      min_fault_a: 736.77
      floor_a: 593.5
      blind: false
      sGroup: 3
    - lines_out:
      - L1213
      sources_out:
      - S6
      min_fault_a: 736.75
      floor_a: 483.25
      blind: false
      sGroup: 3
    - lines_out:
      - L1011
      sources_out:
      - S6
      min_fault_a: 734.49
      floor_a: 527.03
      blind: false
      sGroup: 3
    - lines_out:
      - L1314
      sources_out:
      - S6
      min_fault_a: 734.1
      floor_a: 526.84
      blind: false
      sGroup: 3
    - lines_out:
      - L34
      sources_out: []
      min_fault_a: 724.02
      floor_a: 417.23
      blind: false
      sGroup: 3
    - lines_out:
      - L611
      sources_out: []
      min_fault_a: 723.56
      floor_a: 487.05
      blind: false
      sGroup: 3
    - lines_out:
      - L611
      sources_out:
      - S2
      min_fault_a: 723.4
      floor_a: 473.68
      blind: false
      sGroup: 3
    - lines_out:
      - L56
      sources_out:
      - S2
      min_fault_a: 721.53
      floor_a: 468.38
      blind: false
      sGroup: 3
    - lines_out:
      - L914
      sources_out:
      - S6
      min_fault_a: 716.61
      floor_a: 629.79
      blind: false
      sGroup: 3
    - lines_out:
      - L910
      sources_out:
      - S6
      min_fault_a: 714.98
      floor_a: 630.6
      blind: false
      sGroup: 3
    - lines_out:
      - L78
      sources_out:
      - S3
      min_fault_a: 713.94
      floor_a: 125.58
      blind: false
      sGroup: 3
    - lines_out:
      - L23
      sources_out: []
      min_fault_a: 711.87
      floor_a: 225.49
      blind: false
      sGroup: 3
    - lines_out:
      - L56
      sources_out: []
      min_fault_a: 708.51
      floor_a: 469.96
      blind: false
      sGroup: 3
    - lines_out:
      - L1314
      sources_out:
      - S2
      min_fault_a: 707.26
      floor_a: 487.83
      blind: false
      sGroup: 4
    - lines_out:
      - L1314
      sources_out: []
      min_fault_a: 705.44
      floor_a: 486.48
      blind: false
      sGroup: 4
    - lines_out:
      - L56
      sources_out:
      - S3
      min_fault_a: 703.97
      floor_a: 464.28
      blind: false
      sGroup: 4
    - lines_out:
      - L1011
      sources_out:
      - S2
      min_fault_a: 703.09
      floor_a: 491.75
      blind: false
      sGroup: 4
    - lines_out:
      - L1011
      sources_out: []
      min_fault_a: 701.83
      floor_a: 488.3
      blind: false
      sGroup: 4
    - lines_out:
      - L25
      sources_out: []
      min_fault_a: 699.75
      floor_a: 236.93
      blind: false
      sGroup: 4
    - lines_out:
      - L613
      sources_out:
      - S2
      min_fault_a: 698.49
      floor_a: 460.54
      blind: false
      sGroup: 4
    - lines_out:
      - L49
      sources_out:
      - S3
      min_fault_a: 695.7
      floor_a: 712.93
      blind: true
      sGroup: 9
    - lines_out:
      - L613
      sources_out: []
      min_fault_a: 695.09
      floor_a: 472.62
      blind: false
      sGroup: 4
    - lines_out:
      - L611
      sources_out:
      - S3
      min_fault_a: 694.47
      floor_a: 478.04
      blind: false
      sGroup: 4
    - lines_out:
      - L34
      sources_out:
      - S2
      min_fault_a: 693.27
      floor_a: 414.94
      blind: false
      sGroup: 4
    - lines_out:
      - L12
      sources_out:
      - S8
      min_fault_a: 691.78
      floor_a: 139.54
      blind: false
      sGroup: 4
    - lines_out:
      - L15
      sources_out:
      - S8
      min_fault_a: 690.8
      floor_a: 182.41
      blind: false
      sGroup: 4
    - lines_out:
      - L612
      sources_out:
      - S2
      min_fault_a: 690.47
      floor_a: 457.31
      blind: false
      sGroup: 4
    - lines_out:
      - L914
      sources_out:
      - S2
      min_fault_a: 688.58
      floor_a: 571.94
      blind: false
      sGroup: 4
    - lines_out:
      - L612
      sources_out: []
      min_fault_a: 688.23
      floor_a: 469.6
      blind: false
      sGroup: 4
    - lines_out:
      - L25
      sources_out:
      - S2
      min_fault_a: 687.73
      floor_a: 249.81
      blind: false
      sGroup: 4
    - lines_out:
      - L1213
      sources_out:
      - S2
      min_fault_a: 687.67
      floor_a: 440.59
      blind: false
      sGroup: 4
    - lines_out:
      - L1314
      sources_out:
      - S3
      min_fault_a: 686.38
      floor_a: 491.18
      blind: false
      sGroup: 4
    - lines_out: []
      sources_out:
      - S2
      min_fault_a: 686.31
      floor_a: 546.95
      blind: false
      sGroup: 4
    - lines_out:
      - L914
      sources_out: []
      min_fault_a: 685.47
      floor_a: 583.91
      blind: false
      sGroup: 4
    - lines_out:
      - L1213
      sources_out: []
      min_fault_a: 685.25
      floor_a: 440.88
      blind: false
      sGroup: 4
    - lines_out: []
      sources_out: []
      min_fault_a: 682.44
      floor_a: 539.85
      blind: false
      sGroup: 4
    - lines_out:
      - L910
      sources_out:
      - S2
      min_fault_a: 681.44
      floor_a: 571.63
      blind: false
      sGroup: 4
    - lines_out:
      - L1011
      sources_out:
      - S3
      min_fault_a: 679.53
      floor_a: 494.18
      blind: false
      sGroup: 4
    - lines_out:
      - L910
      sources_out: []
      min_fault_a: 678.09
      floor_a: 584.26
      blind: false
      sGroup: 4
    - lines_out:
      - L914
      sources_out:
      - S3
      min_fault_a: 670.36
      floor_a: 620.43
      blind: true
      sGroup: 7
    - lines_out:
      - L613
      sources_out:
      - S3
      min_fault_a: 665.07
      floor_a: 462.23
      blind: false
      sGroup: 4
    - lines_out:
      - L910
      sources_out:
      - S3
      min_fault_a: 661.31
      floor_a: 621.52
      blind: true
      sGroup: 8
    - lines_out:
      - L49
      sources_out:
      - S1
      min_fault_a: 655.63
      floor_a: 364.72
      blind: false
      sGroup: 4
    - lines_out:
      - L612
      sources_out:
      - S3
      min_fault_a: 654.47
      floor_a: 456.87
      blind: false
      sGroup: 4
    - lines_out:
      - L1213
      sources_out:
      - S3
      min_fault_a: 651.93
      floor_a: 436.06
      blind: false
      sGroup: 4
    - lines_out: []
      sources_out:
      - S3
      min_fault_a: 649.74
      floor_a: 586.67
      blind: false
      sGroup: 4
    - lines_out:
      - L24
      sources_out:
      - S8
      min_fault_a: 648.8
      floor_a: 304.0
      blind: false
      sGroup: 4
    - lines_out:
      - L12
      sources_out:
      - S6
      min_fault_a: 645.27
      floor_a: 124.22
      blind: false
      sGroup: 4
    - lines_out:
      - L24
      sources_out:
      - S6
      min_fault_a: 638.74
      floor_a: 291.4
      blind: false
      sGroup: 4
    - lines_out:
      - L611
      sources_out:
      - S1
      min_fault_a: 637.19
      floor_a: 183.28
      blind: false
      sGroup: 4
    - lines_out:
      - L12
      sources_out: []
      min_fault_a: 637.16
      floor_a: 114.89
      blind: false
      sGroup: 4
    - lines_out:
      - L25
      sources_out:
      - S3
      min_fault_a: 633.96
      floor_a: 308.27
      blind: false
      sGroup: 4
    - lines_out:
      - L45
      sources_out:
      - S8
      min_fault_a: 632.83
      floor_a: 359.36
      blind: false
      sGroup: 4
    - lines_out:
      - L15
      sources_out: []
      min_fault_a: 628.33
      floor_a: 182.52
      blind: false
      sGroup: 4
    - lines_out:
      - L15
      sources_out:
      - S6
      min_fault_a: 627.94
      floor_a: 167.01
      blind: false
      sGroup: 4
    - lines_out:
      - L25
      sources_out:
      - S1
      min_fault_a: 625.47
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L613
      sources_out:
      - S1
      min_fault_a: 622.78
      floor_a: 178.46
      blind: false
      sGroup: 4
    - lines_out:
      - L612
      sources_out:
      - S1
      min_fault_a: 617.39
      floor_a: 184.08
      blind: false
      sGroup: 4
    - lines_out:
      - L12
      sources_out:
      - S1
      min_fault_a: 616.55
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L15
      sources_out:
      - S1
      min_fault_a: 616.55
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L1011
      sources_out:
      - S1
      min_fault_a: 611.63
      floor_a: 208.7
      blind: false
      sGroup: 4
    - lines_out:
      - L1314
      sources_out:
      - S1
      min_fault_a: 611.62
      floor_a: 202.11
      blind: false
      sGroup: 4
    - lines_out:
      - L1213
      sources_out:
      - S1
      min_fault_a: 611.6
      floor_a: 173.46
      blind: false
      sGroup: 4
    - lines_out: []
      sources_out:
      - S1
      min_fault_a: 611.01
      floor_a: 346.49
      blind: false
      sGroup: 4
    - lines_out:
      - L23
      sources_out:
      - S1
      min_fault_a: 610.72
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L23
      sources_out:
      - S3
      min_fault_a: 608.4
      floor_a: 246.01
      blind: false
      sGroup: 4
    - lines_out:
      - L78
      sources_out:
      - S1
      min_fault_a: 607.38
      floor_a: 142.94
      blind: false
      sGroup: 5
    - lines_out:
      - L45
      sources_out:
      - S6
      min_fault_a: 605.0
      floor_a: 346.89
      blind: false
      sGroup: 5
    - lines_out:
      - L24
      sources_out:
      - S3
      min_fault_a: 604.52
      floor_a: 300.07
      blind: false
      sGroup: 5
    - lines_out:
      - L34
      sources_out:
      - S3
      min_fault_a: 597.75
      floor_a: 404.0
      blind: false
      sGroup: 5
    - lines_out:
      - L15
      sources_out:
      - S2
      min_fault_a: 594.01
      floor_a: 176.21
      blind: false
      sGroup: 5
    - lines_out:
      - L24
      sources_out: []
      min_fault_a: 590.52
      floor_a: 307.36
      blind: false
      sGroup: 5
    - lines_out:
      - L914
      sources_out:
      - S1
      min_fault_a: 587.55
      floor_a: 284.65
      blind: false
      sGroup: 5
    - lines_out:
      - L56
      sources_out:
      - S1
      min_fault_a: 584.94
      floor_a: 143.66
      blind: false
      sGroup: 5
    - lines_out:
      - L910
      sources_out:
      - S1
      min_fault_a: 581.14
      floor_a: 286.87
      blind: false
      sGroup: 5
    - lines_out:
      - L12
      sources_out:
      - S2
      min_fault_a: 580.55
      floor_a: 110.36
      blind: false
      sGroup: 5
    - lines_out:
      - L45
      sources_out: []
      min_fault_a: 578.38
      floor_a: 350.41
      blind: false
      sGroup: 5
    - lines_out:
      - L24
      sources_out:
      - S2
      min_fault_a: 569.94
      floor_a: 302.54
      blind: false
      sGroup: 5
    - lines_out:
      - L45
      sources_out:
      - S1
      min_fault_a: 566.65
      floor_a: 157.93
      blind: false
      sGroup: 5
    - lines_out:
      - L24
      sources_out:
      - S1
      min_fault_a: 559.67
      floor_a: 120.12
      blind: false
      sGroup: 5
    - lines_out:
      - L45
      sources_out:
      - S2
      min_fault_a: 551.02
      floor_a: 354.75
      blind: false
      sGroup: 5
    - lines_out:
      - L15
      sources_out:
      - S3
      min_fault_a: 535.16
      floor_a: 168.53
      blind: false
      sGroup: 5
    - lines_out:
      - L45
      sources_out:
      - S3
      min_fault_a: 510.69
      floor_a: 357.19
      blind: false
      sGroup: 5
    - lines_out:
      - L12
      sources_out:
      - S3
      min_fault_a: 494.79
      floor_a: 149.47
      blind: false
      sGroup: 6
    - lines_out:
      - L34
      sources_out:
      - S1
      min_fault_a: 492.01
      floor_a: 114.76
      blind: false
      sGroup: 6
  R49:
    relay: R49
    width_a: 75.0
    groups:
    - sGroup: 1
      lower_a: 705.51
      upper_a: 780.51
      StrVal: 472.17
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 2
      lower_a: 630.51
      upper_a: 705.51
      StrVal: 351.36
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 3
      lower_a: 555.51
      upper_a: 630.51
      StrVal: 364.39
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 4
      lower_a: 480.51
      upper_a: 555.51
      StrVal: 373.98
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 5
      lower_a: 405.51
      upper_a: 480.51
      StrVal: 375.38
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 6
      lower_a: 330.51
      upper_a: 405.51
      StrVal: 330.46
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 7
      lower_a: 255.51
      upper_a: 330.51
      StrVal: 244.16
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 8
      lower_a: 383.17
      upper_a: 458.17
      StrVal: 383.17
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 9
      lower_a: 384.68
      upper_a: 459.68
      StrVal: 384.68
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 10
      lower_a: 405.05
      upper_a: 480.05
      StrVal: 405.05
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 11
      lower_a: 422.08
      upper_a: 497.08
      StrVal: 422.08
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 12
      lower_a: 425.32
      upper_a: 500.32
      StrVal: 425.32
      TmMult: 0.025
      curve: standard inverse/IEC
    selection:
    - lines_out:
      - L79
      sources_out:
      - S6
      min_fault_a: 780.51
      floor_a: 472.17
      blind: false
      sGroup: 1
    - lines_out:
      - L79
      sources_out: []
      min_fault_a: 691.21
      floor_a: 320.02
      blind: false
      sGroup: 2
    - lines_out:
      - L79
      sources_out:
      - S2
      min_fault_a: 631.78
      floor_a: 339.96
      blind: false
      sGroup: 2
    - lines_out:
      - L47
      sources_out:
      - S6
      min_fault_a: 631.63
      floor_a: 351.36
      blind: false
      sGroup: 2
    - lines_out:
      - L79
      sources_out:
      - S8
      min_fault_a: 617.31
      floor_a: 334.99
      blind: false
      sGroup: 3
    - lines_out:
      - L79
      sources_out:
      - S1
      min_fault_a: 612.49
      floor_a: 254.85
      blind: false
      sGroup: 3
    - lines_out:
      - L47
      sources_out:
      - S8
      min_fault_a: 599.21
      floor_a: 364.39
      blind: false
      sGroup: 3
    - lines_out:
      - L79
      sources_out:
      - S3
      min_fault_a: 594.7
      floor_a: 349.53
      blind: false
      sGroup: 3
    - lines_out:
      - L47
      sources_out: []
      min_fault_a: 550.25
      floor_a: 364.11
      blind: false
      sGroup: 4
    - lines_out:
      - L47
      sources_out:
      - S2
      min_fault_a: 503.49
      floor_a: 373.98
      blind: false
      sGroup: 4
    - lines_out:
      - L56
      sources_out:
      - S6
      min_fault_a: 472.89
      floor_a: 344.26
      blind: false
      sGroup: 5
    - lines_out:
      - L47
      sources_out:
      - S1
      min_fault_a: 451.47
      floor_a: 116.5
      blind: false
      sGroup: 5
    - lines_out:
      - L47
      sources_out:
      - S3
      min_fault_a: 446.48
      floor_a: 375.38
      blind: false
      sGroup: 5
    - lines_out:
      - L611
      sources_out:
      - S6
      min_fault_a: 400.85
      floor_a: 353.87
      blind: true
      sGroup: 3
    - lines_out:
      - L25
      sources_out:
      - S6
      min_fault_a: 400.48
      floor_a: 228.2
      blind: false
      sGroup: 6
    - lines_out:
      - L78
      sources_out:
      - S6
      min_fault_a: 398.81
      floor_a: 237.16
      blind: false
      sGroup: 6
    - lines_out:
      - L34
      sources_out:
      - S6
      min_fault_a: 397.18
      floor_a: 192.15
      blind: false
      sGroup: 6
    - lines_out:
      - L23
      sources_out:
      - S6
      min_fault_a: 395.59
      floor_a: 215.12
      blind: false
      sGroup: 6
    - lines_out:
      - L56
      sources_out:
      - S8
      min_fault_a: 393.64
      floor_a: 258.29
      blind: false
      sGroup: 6
    - lines_out:
      - L613
      sources_out:
      - S6
      min_fault_a: 393.38
      floor_a: 347.24
      blind: true
      sGroup: 2
    - lines_out:
      - L1314
      sources_out:
      - S6
      min_fault_a: 393.34
      floor_a: 383.17
      blind: true
      sGroup: 8
    - lines_out:
      - L1011
      sources_out:
      - S6
      min_fault_a: 392.79
      floor_a: 384.68
      blind: true
      sGroup: 9
    - lines_out:
      - L612
      sources_out:
      - S6
      min_fault_a: 391.28
      floor_a: 330.46
      blind: false
      sGroup: 6
    - lines_out: []
      sources_out:
      - S6
      min_fault_a: 390.02
      floor_a: 381.73
      blind: true
      sGroup: 8
    - lines_out:
      - L1213
      sources_out:
      - S6
      min_fault_a: 389.97
      floor_a: 338.32
      blind: true
      sGroup: 2
    - lines_out:
      - L914
      sources_out:
      - S6
      min_fault_a: 385.61
      floor_a: 453.87
      blind: true
      sGroup: 1
    - lines_out:
      - L910
      sources_out:
      - S6
      min_fault_a: 383.33
      floor_a: 454.59
      blind: true
      sGroup: 1
    - lines_out:
      - L611
      sources_out:
      - S8
      min_fault_a: 381.74
      floor_a: 325.93
      blind: false
      sGroup: 6
    - lines_out:
      - L1314
      sources_out:
      - S8
      min_fault_a: 379.31
      floor_a: 351.83
      blind: true
      sGroup: 3
    - lines_out:
      - L1011
      sources_out:
      - S8
      min_fault_a: 373.93
      floor_a: 353.34
      blind: true
      sGroup: 3
    - lines_out:
      - L914
      sources_out:
      - S8
      min_fault_a: 370.84
      floor_a: 422.0
      blind: true
      sGroup: 11
    - lines_out:
      - L25
      sources_out:
      - S8
      min_fault_a: 366.88
      floor_a: 123.92
      blind: false
      sGroup: 6
    - lines_out:
      - L611
      sources_out: []
      min_fault_a: 365.37
      floor_a: 315.39
      blind: false
      sGroup: 6
    - lines_out:
      - L611
      sources_out:
      - S2
      min_fault_a: 364.79
      floor_a: 332.19
      blind: true
      sGroup: 2
    - lines_out:
      - L910
      sources_out:
      - S8
      min_fault_a: 363.75
      floor_a: 422.08
      blind: true
      sGroup: 11
    - lines_out:
      - L23
      sources_out:
      - S2
      min_fault_a: 363.52
      floor_a: 129.11
      blind: false
      sGroup: 6
    - lines_out:
      - L56
      sources_out:
      - S2
      min_fault_a: 363.44
      floor_a: 268.09
      blind: false
      sGroup: 6
    - lines_out:
      - L613
      sources_out:
      - S8
      min_fault_a: 361.72
      floor_a: 318.57
      blind: false
      sGroup: 6
    - lines_out:
      - L1314
      sources_out: []
      min_fault_a: 361.02
      floor_a: 338.72
      blind: true
      sGroup: 2
    - lines_out:
      - L56
      sources_out: []
      min_fault_a: 360.18
      floor_a: 261.33
      blind: false
      sGroup: 6
    - lines_out:
      - L15
      sources_out:
      - S6
      min_fault_a: 359.25
      floor_a: 226.99
      blind: false
      sGroup: 6
    - lines_out:
      - L1314
      sources_out:
      - S2
      min_fault_a: 358.63
      floor_a: 356.22
      blind: true
      sGroup: 3
    - lines_out:
      - L34
      sources_out:
      - S8
      min_fault_a: 358.63
      floor_a: 146.4
      blind: false
      sGroup: 6
    - lines_out:
      - L23
      sources_out:
      - S8
      min_fault_a: 357.6
      floor_a: 135.05
      blind: false
      sGroup: 6
    - lines_out:
      - L12
      sources_out:
      - S6
      min_fault_a: 357.31
      floor_a: 200.8
      blind: false
      sGroup: 6
    - lines_out:
      - L1011
      sources_out: []
      min_fault_a: 356.61
      floor_a: 339.69
      blind: true
      sGroup: 2
    - lines_out:
      - L612
      sources_out:
      - S8
      min_fault_a: 356.48
      floor_a: 308.99
      blind: false
      sGroup: 6
    - lines_out:
      - L1011
      sources_out:
      - S2
      min_fault_a: 355.62
      floor_a: 357.19
      blind: true
      sGroup: 3
    - lines_out:
      - L78
      sources_out:
      - S2
      min_fault_a: 354.4
      floor_a: 99.34
      blind: false
      sGroup: 6
    - lines_out:
      - L1213
      sources_out:
      - S8
      min_fault_a: 353.94
      floor_a: 309.65
      blind: false
      sGroup: 6
    - lines_out:
      - L78
      sources_out: []
      min_fault_a: 352.6
      floor_a: 112.09
      blind: false
      sGroup: 6
    - lines_out:
      - L78
      sources_out:
      - S8
      min_fault_a: 352.6
      floor_a: 112.09
      blind: false
      sGroup: 6
    - lines_out: []
      sources_out:
      - S8
      min_fault_a: 352.6
      floor_a: 349.38
      blind: true
      sGroup: 2
    - lines_out:
      - L914
      sources_out: []
      min_fault_a: 351.76
      floor_a: 404.94
      blind: true
      sGroup: 10
    - lines_out:
      - L25
      sources_out: []
      min_fault_a: 351.47
      floor_a: 125.59
      blind: false
      sGroup: 6
    - lines_out:
      - L45
      sources_out:
      - S6
      min_fault_a: 350.83
      floor_a: 205.53
      blind: false
      sGroup: 6
    - lines_out:
      - L613
      sources_out:
      - S2
      min_fault_a: 349.43
      floor_a: 325.07
      blind: false
      sGroup: 6
    - lines_out:
      - L914
      sources_out:
      - S2
      min_fault_a: 349.29
      floor_a: 425.32
      blind: true
      sGroup: 12
    - lines_out:
      - L613
      sources_out: []
      min_fault_a: 349.09
      floor_a: 307.86
      blind: false
      sGroup: 6
    - lines_out:
      - L611
      sources_out:
      - S1
      min_fault_a: 349.0
      floor_a: 170.16
      blind: false
      sGroup: 6
    - lines_out:
      - L23
      sources_out: []
      min_fault_a: 348.57
      floor_a: 141.34
      blind: false
      sGroup: 6
    - lines_out:
      - L34
      sources_out: []
      min_fault_a: 348.39
      floor_a: 155.29
      blind: false
      sGroup: 6
    - lines_out:
      - L910
      sources_out: []
      min_fault_a: 345.72
      floor_a: 405.05
      blind: true
      sGroup: 10
    - lines_out:
      - L910
      sources_out:
      - S2
      min_fault_a: 344.88
      floor_a: 425.31
      blind: true
      sGroup: 12
    - lines_out:
      - L612
      sources_out:
      - S2
      min_fault_a: 344.61
      floor_a: 315.71
      blind: false
      sGroup: 6
    - lines_out:
      - L612
      sources_out: []
      min_fault_a: 344.59
      floor_a: 297.88
      blind: false
      sGroup: 6
    - lines_out:
      - L25
      sources_out:
      - S2
      min_fault_a: 343.86
      floor_a: 127.82
      blind: false
      sGroup: 6
    - lines_out:
      - L24
      sources_out:
      - S6
      min_fault_a: 343.66
      floor_a: 190.31
      blind: false
      sGroup: 6
    - lines_out:
      - L1314
      sources_out:
      - S1
      min_fault_a: 342.92
      floor_a: 198.04
      blind: false
      sGroup: 6
    - lines_out:
      - L1213
      sources_out: []
      min_fault_a: 342.44
      floor_a: 297.19
      blind: false
      sGroup: 6
    - lines_out:
      - L1213
      sources_out:
      - S2
      min_fault_a: 342.28
      floor_a: 316.2
      blind: false
      sGroup: 6
    - lines_out: []
      sources_out: []
      min_fault_a: 341.83
      floor_a: 336.2
      blind: true
      sGroup: 2
    - lines_out: []
      sources_out:
      - S2
      min_fault_a: 341.3
      floor_a: 352.88
      blind: true
      sGroup: 3
    - lines_out:
      - L1011
      sources_out:
      - S1
      min_fault_a: 339.57
      floor_a: 203.48
      blind: false
      sGroup: 6
    - lines_out:
      - L56
      sources_out:
      - S3
      min_fault_a: 338.67
      floor_a: 257.18
      blind: false
      sGroup: 6
    - lines_out:
      - L611
      sources_out:
      - S3
      min_fault_a: 333.54
      floor_a: 342.18
      blind: true
      sGroup: 2
    - lines_out:
      - L34
      sources_out:
      - S2
      min_fault_a: 333.4
      floor_a: 147.64
      blind: false
      sGroup: 6
    - lines_out:
      - L914
      sources_out:
      - S1
      min_fault_a: 332.56
      floor_a: 234.82
      blind: false
      sGroup: 6
    - lines_out:
      - L12
      sources_out: []
      min_fault_a: 331.51
      floor_a: 95.71
      blind: false
      sGroup: 6
    - lines_out:
      - L56
      sources_out:
      - S1
      min_fault_a: 331.09
      floor_a: 106.46
      blind: false
      sGroup: 6
    - lines_out:
      - L12
      sources_out:
      - S8
      min_fault_a: 330.91
      floor_a: 111.63
      blind: false
      sGroup: 6
    - lines_out:
      - L613
      sources_out:
      - S1
      min_fault_a: 330.7
      floor_a: 165.83
      blind: false
      sGroup: 6
    - lines_out:
      - L1314
      sources_out:
      - S3
      min_fault_a: 328.69
      floor_a: 372.6
      blind: true
      sGroup: 4
    - lines_out:
      - L910
      sources_out:
      - S1
      min_fault_a: 328.08
      floor_a: 234.97
      blind: false
      sGroup: 7
    - lines_out:
      - L25
      sources_out:
      - S1
      min_fault_a: 328.0
      floor_a: 105.52
      blind: false
      sGroup: 7
    - lines_out:
      - L15
      sources_out:
      - S8
      min_fault_a: 325.48
      floor_a: 140.37
      blind: false
      sGroup: 7
    - lines_out:
      - L1011
      sources_out:
      - S3
      min_fault_a: 325.16
      floor_a: 374.11
      blind: true
      sGroup: 5
    - lines_out:
      - L612
      sources_out:
      - S1
      min_fault_a: 324.91
      floor_a: 159.86
      blind: false
      sGroup: 7
    - lines_out:
      - L23
      sources_out:
      - S1
      min_fault_a: 323.51
      floor_a: 101.37
      blind: false
      sGroup: 7
    - lines_out:
      - L15
      sources_out:
      - S1
      min_fault_a: 323.44
      floor_a: 99.12
      blind: false
      sGroup: 7
    - lines_out:
      - L12
      sources_out:
      - S1
      min_fault_a: 323.43
      floor_a: 99.12
      blind: false
      sGroup: 7
    - lines_out:
      - L1213
      sources_out:
      - S1
      min_fault_a: 322.32
      floor_a: 169.79
      blind: false
      sGroup: 7
    - lines_out: []
      sources_out:
      - S1
      min_fault_a: 321.22
      floor_a: 244.16
      blind: false
      sGroup: 7
    - lines_out:
      - L15
      sources_out: []
      min_fault_a: 320.15
      floor_a: 140.37
      blind: false
      sGroup: 7
    - lines_out:
      - L914
      sources_out:
      - S3
      min_fault_a: 319.94
      floor_a: 448.54
      blind: true
      sGroup: 1
    - lines_out:
      - L613
      sources_out:
      - S3
      min_fault_a: 316.4
      floor_a: 334.32
      blind: true
      sGroup: 2
    - lines_out:
      - L78
      sources_out:
      - S3
      min_fault_a: 315.77
      floor_a: 80.78
      blind: false
      sGroup: 7
    - lines_out:
      - L910
      sources_out:
      - S3
      min_fault_a: 314.84
      floor_a: 448.65
      blind: true
      sGroup: 1
    - lines_out:
      - L612
      sources_out:
      - S3
      min_fault_a: 312.16
      floor_a: 321.55
      blind: true
      sGroup: 6
    - lines_out:
      - L45
      sources_out:
      - S8
      min_fault_a: 311.12
      floor_a: 118.64
      blind: false
      sGroup: 7
    - lines_out:
      - L45
      sources_out: []
      min_fault_a: 311.09
      floor_a: 118.01
      blind: false
      sGroup: 7
    - lines_out:
      - L1213
      sources_out:
      - S3
      min_fault_a: 309.78
      floor_a: 325.64
      blind: true
      sGroup: 6
    - lines_out:
      - L45
      sources_out:
      - S1
      min_fault_a: 308.85
      floor_a: 97.91
      blind: false
      sGroup: 7
    - lines_out: []
      sources_out:
      - S3
      min_fault_a: 308.57
      floor_a: 370.54
      blind: true
      sGroup: 4
    - lines_out:
      - L25
      sources_out:
      - S3
      min_fault_a: 308.38
      floor_a: 146.61
      blind: false
      sGroup: 7
    - lines_out:
      - L15
      sources_out:
      - S2
      min_fault_a: 307.33
      floor_a: 136.79
      blind: false
      sGroup: 7
    - lines_out:
      - L24
      sources_out:
      - S8
      min_fault_a: 306.74
      floor_a: 126.03
      blind: false
      sGroup: 7
    - lines_out:
      - L24
      sources_out: []
      min_fault_a: 303.72
      floor_a: 129.44
      blind: false
      sGroup: 7
    - lines_out:
      - L12
      sources_out:
      - S2
      min_fault_a: 300.77
      floor_a: 77.58
      blind: false
      sGroup: 7
    - lines_out:
      - L78
      sources_out:
      - S1
      min_fault_a: 297.33
      floor_a: 99.77
      blind: false
      sGroup: 7
    - lines_out:
      - L24
      sources_out:
      - S1
      min_fault_a: 297.14
      floor_a: 85.82
      blind: false
      sGroup: 7
    - lines_out:
      - L45
      sources_out:
      - S2
      min_fault_a: 295.77
      floor_a: 119.13
      blind: false
      sGroup: 7
    - lines_out:
      - L34
      sources_out:
      - S3
      min_fault_a: 295.02
      floor_a: 159.51
      blind: false
      sGroup: 7
    - lines_out:
      - L24
      sources_out:
      - S2
      min_fault_a: 294.88
      floor_a: 123.93
      blind: false
      sGroup: 7
    - lines_out:
      - L23
      sources_out:
      - S3
      min_fault_a: 294.79
      floor_a: 147.12
      blind: false
      sGroup: 7
    - lines_out:
      - L15
      sources_out:
      - S3
      min_fault_a: 270.42
      floor_a: 133.3
      blind: false
      sGroup: 7
    - lines_out:
      - L34
      sources_out:
      - S1
      min_fault_a: 269.33
      floor_a: 80.7
      blind: false
      sGroup: 7
    - lines_out:
      - L24
      sources_out:
      - S3
      min_fault_a: 269.25
      floor_a: 136.65
      blind: false
      sGroup: 7
    - lines_out:
      - L12
      sources_out:
      - S3
      min_fault_a: 267.02
      floor_a: 78.62
      blind: false
      sGroup: 7
    - lines_out:
      - L45
      sources_out:
      - S3
      min_fault_a: 256.48
      floor_a: 131.92
      blind: false
      sGroup: 7
  R51:
    relay: R51
    width_a: 65.0
    groups:
    - sGroup: 1
      lower_a: 625.57
      upper_a: 690.57
      StrVal: 312.79
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 2
      lower_a: 560.57
      upper_a: 625.57
      StrVal: 280.29
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 3
      lower_a: 495.57
      upper_a: 560.57
      StrVal: 247.79
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 4
      lower_a: 430.57
      upper_a: 495.57
      StrVal: 215.29
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 5
      lower_a: 365.57
      upper_a: 430.57
      StrVal: 182.79
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 6
      lower_a: 300.57
      upper_a: 365.57
      StrVal: 150.29
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 7
      lower_a: 235.57
      upper_a: 300.57
      StrVal: 117.79
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 8
      lower_a: 170.57
      upper_a: 235.57
      StrVal: 85.29
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 9
      lower_a: 105.57
      upper_a: 170.57
      StrVal: 52.79
      TmMult: 0.025
      curve: standard inverse/IEC
    selection:
    - lines_out:
      - L12
      sources_out: []
      min_fault_a: 690.57
      floor_a: 55.27
      blind: false
      sGroup: 1
    - lines_out:
      - L12
      sources_out:
      - S1
      min_fault_a: 677.88
      floor_a: 232.32
      blind: false
      sGroup: 1
    - lines_out:
      - L12
      sources_out:
      - S8
      min_fault_a: 585.17
      floor_a: 50.0
      blind: false
      sGroup: 2
    - lines_out:
      - L12
      sources_out:
      - S2
      min_fault_a: 509.72
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out:
      - L12
      sources_out:
      - S3
      min_fault_a: 455.75
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L25
      sources_out: []
      min_fault_a: 422.41
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L25
      sources_out:
      - S1
      min_fault_a: 421.84
      floor_a: 63.73
      blind: false
      sGroup: 5
    - lines_out:
      - L24
      sources_out: []
      min_fault_a: 416.56
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L23
      sources_out:
      - S1
      min_fault_a: 414.25
      floor_a: 67.83
      blind: false
      sGroup: 5
    - lines_out:
      - L24
      sources_out:
      - S1
      min_fault_a: 414.23
      floor_a: 52.38
      blind: false
      sGroup: 5
    - lines_out:
      - L23
      sources_out: []
      min_fault_a: 414.21
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L1314
      sources_out: []
      min_fault_a: 414.06
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L1011
      sources_out: []
      min_fault_a: 413.6
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L1314
      sources_out:
      - S1
      min_fault_a: 412.36
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L1011
      sources_out:
      - S1
      min_fault_a: 411.89
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L914
      sources_out: []
      min_fault_a: 411.13
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L1213
      sources_out: []
      min_fault_a: 410.54
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out: []
      sources_out: []
      min_fault_a: 410.33
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L914
      sources_out:
      - S1
      min_fault_a: 409.76
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L1213
      sources_out:
      - S1
      min_fault_a: 409.42
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L910
      sources_out: []
      min_fault_a: 409.11
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L611
      sources_out: []
      min_fault_a: 408.37
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L613
      sources_out: []
      min_fault_a: 408.28
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out: []
      sources_out:
      - S1
      min_fault_a: 408.13
      floor_a: 84.91
      blind: false
      sGroup: 5
    - lines_out:
      - L49
      sources_out: []
      min_fault_a: 407.7
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L612
      sources_out: []
      min_fault_a: 407.35
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L613
      sources_out:
      - S1
      min_fault_a: 407.21
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L611
      sources_out:
      - S1
      min_fault_a: 407.18
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L910
      sources_out:
      - S1
      min_fault_a: 407.05
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L612
      sources_out:
      - S1
      min_fault_a: 406.21
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L79
      sources_out:
      - S1
      min_fault_a: 405.84
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L79
      sources_out: []
      min_fault_a: 405.47
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L49
      sources_out:
      - S1
      min_fault_a: 405.37
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L34
      sources_out: []
      min_fault_a: 397.4
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L34
      sources_out:
      - S1
      min_fault_a: 397.38
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L47
      sources_out: []
      min_fault_a: 391.31
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L47
      sources_out:
      - S1
      min_fault_a: 391.1
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L12
      sources_out:
      - S6
      min_fault_a: 389.09
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L23
      sources_out:
      - S2
      min_fault_a: 388.68
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L25
      sources_out:
      - S2
      min_fault_a: 382.19
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L24
      sources_out:
      - S2
      min_fault_a: 379.73
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L1314
      sources_out:
      - S2
      min_fault_a: 375.75
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L914
      sources_out:
      - S2
      min_fault_a: 375.68
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L1011
      sources_out:
      - S2
      min_fault_a: 375.24
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L910
      sources_out:
      - S2
      min_fault_a: 373.37
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L1213
      sources_out:
      - S2
      min_fault_a: 371.67
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L79
      sources_out:
      - S2
      min_fault_a: 371.64
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out: []
      sources_out:
      - S2
      min_fault_a: 371.63
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L613
      sources_out:
      - S2
      min_fault_a: 369.13
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L611
      sources_out:
      - S2
      min_fault_a: 368.63
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L34
      sources_out:
      - S2
      min_fault_a: 368.61
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L612
      sources_out:
      - S2
      min_fault_a: 368.27
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L49
      sources_out:
      - S2
      min_fault_a: 366.82
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L45
      sources_out: []
      min_fault_a: 365.17
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L45
      sources_out:
      - S1
      min_fault_a: 364.15
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L25
      sources_out:
      - S8
      min_fault_a: 350.37
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L47
      sources_out:
      - S2
      min_fault_a: 347.92
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L1314
      sources_out:
      - S8
      min_fault_a: 347.13
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L1011
      sources_out:
      - S8
      min_fault_a: 346.49
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L914
      sources_out:
      - S8
      min_fault_a: 344.72
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L78
      sources_out:
      - S1
      min_fault_a: 343.88
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L23
      sources_out:
      - S8
      min_fault_a: 342.74
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L910
      sources_out:
      - S8
      min_fault_a: 341.94
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L79
      sources_out:
      - S8
      min_fault_a: 341.46
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L1213
      sources_out:
      - S8
      min_fault_a: 341.14
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L78
      sources_out: []
      min_fault_a: 340.87
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L78
      sources_out:
      - S8
      min_fault_a: 340.87
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out: []
      sources_out:
      - S8
      min_fault_a: 340.87
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L611
      sources_out:
      - S8
      min_fault_a: 340.52
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L613
      sources_out:
      - S8
      min_fault_a: 340.32
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L24
      sources_out:
      - S8
      min_fault_a: 338.15
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L49
      sources_out:
      - S8
      min_fault_a: 337.82
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L612
      sources_out:
      - S8
      min_fault_a: 337.64
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L45
      sources_out:
      - S2
      min_fault_a: 331.18
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L47
      sources_out:
      - S8
      min_fault_a: 326.75
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L34
      sources_out:
      - S8
      min_fault_a: 323.05
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L45
      sources_out:
      - S8
      min_fault_a: 306.91
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L25
      sources_out:
      - S3
      min_fault_a: 300.64
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L56
      sources_out: []
      min_fault_a: 300.19
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L56
      sources_out:
      - S1
      min_fault_a: 296.98
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L78
      sources_out:
      - S2
      min_fault_a: 292.16
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L24
      sources_out:
      - S3
      min_fault_a: 277.99
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L34
      sources_out:
      - S3
      min_fault_a: 275.73
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L1314
      sources_out:
      - S3
      min_fault_a: 274.71
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L1011
      sources_out:
      - S3
      min_fault_a: 274.14
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L611
      sources_out:
      - S3
      min_fault_a: 271.12
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L56
      sources_out:
      - S2
      min_fault_a: 269.85
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L1213
      sources_out:
      - S3
      min_fault_a: 269.61
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L79
      sources_out:
      - S3
      min_fault_a: 269.38
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out: []
      sources_out:
      - S3
      min_fault_a: 269.37
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L613
      sources_out:
      - S3
      min_fault_a: 269.21
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L914
      sources_out:
      - S3
      min_fault_a: 269.11
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L612
      sources_out:
      - S3
      min_fault_a: 267.83
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L910
      sources_out:
      - S3
      min_fault_a: 267.59
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L49
      sources_out:
      - S3
      min_fault_a: 263.05
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L23
      sources_out:
      - S3
      min_fault_a: 262.39
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L47
      sources_out:
      - S3
      min_fault_a: 254.64
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L45
      sources_out:
      - S3
      min_fault_a: 243.92
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L56
      sources_out:
      - S8
      min_fault_a: 243.71
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L23
      sources_out:
      - S6
      min_fault_a: 213.98
      floor_a: 50.0
      blind: false
      sGroup: 8
    - lines_out:
      - L79
      sources_out:
      - S6
      min_fault_a: 210.23
      floor_a: 50.0
      blind: false
      sGroup: 8
    - lines_out: []
      sources_out:
      - S6
      min_fault_a: 209.94
      floor_a: 50.0
      blind: false
      sGroup: 8
    - lines_out:
      - L1213
      sources_out:
      - S6
      min_fault_a: 209.72
      floor_a: 50.0
      blind: false
      sGroup: 8
    - lines_out:
      - L1314
      sources_out:
      - S6
      min_fault_a: 208.64
      floor_a: 50.0
      blind: false
      sGroup: 8
    - lines_out:
      - L47
      sources_out:
      - S6
      min_fault_a: 208.6
      floor_a: 50.0
      blind: false
      sGroup: 8
    - lines_out:
      - L613
      sources_out:
      - S6
      min_fault_a: 208.45
      floor_a: 50.0
      blind: false
      sGroup: 8
    - lines_out:
      - L1011
      sources_out:
      - S6
      min_fault_a: 208.27
      floor_a: 50.0
      blind: false
      sGroup: 8
    - lines_out:
      - L612
      sources_out:
      - S6
      min_fault_a: 207.51
      floor_a: 50.0
      blind: false
      sGroup: 8
    - lines_out:
      - L24
      sources_out:
      - S6
      min_fault_a: 207.26
      floor_a: 50.0
      blind: false
      sGroup: 8
    - lines_out:
      - L78
      sources_out:
      - S3
      min_fault_a: 207.04
      floor_a: 50.0
      blind: false
      sGroup: 8
    - lines_out:
      - L914
      sources_out:
      - S6
      min_fault_a: 207.01
      floor_a: 50.0
      blind: false
      sGroup: 8
    - lines_out:
      - L910
      sources_out:
      - S6
      min_fault_a: 206.88
      floor_a: 50.0
      blind: false
      sGroup: 8
    - lines_out:
      - L49
      sources_out:
      - S6
      min_fault_a: 203.97
      floor_a: 50.0
      blind: false
      sGroup: 8
    - lines_out:
      - L611
      sources_out:
      - S6
      min_fault_a: 202.35
      floor_a: 50.0
      blind: false
      sGroup: 8
    - lines_out:
      - L25
      sources_out:
      - S6
      min_fault_a: 200.19
      floor_a: 50.0
      blind: false
      sGroup: 8
    - lines_out:
      - L34
      sources_out:
      - S6
      min_fault_a: 190.02
      floor_a: 50.0
      blind: false
      sGroup: 8
    - lines_out:
      - L45
      sources_out:
      - S6
      min_fault_a: 181.43
      floor_a: 50.0
      blind: false
      sGroup: 8
    - lines_out:
      - L56
      sources_out:
      - S3
      min_fault_a: 168.27
      floor_a: 50.0
      blind: false
      sGroup: 9
    - lines_out:
      - L56
      sources_out:
      - S6
      min_fault_a: 155.59
      floor_a: 50.0
      blind: false
      sGroup: 9
    - lines_out:
      - L78
      sources_out:
      - S6
      min_fault_a: 144.17
      floor_a: 50.0
      blind: false
      sGroup: 9
  R52:
    relay: R52
    width_a: 55.0
    groups:
    - sGroup: 1
      lower_a: 528.8
      upper_a: 583.8
      StrVal: 281.95
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 2
      lower_a: 473.8
      upper_a: 528.8
      StrVal: 299.32
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 3
      lower_a: 418.8
      upper_a: 473.8
      StrVal: 296.07
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 4
      lower_a: 363.8
      upper_a: 418.8
      StrVal: 181.9
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 5
      lower_a: 308.8
      upper_a: 363.8
      StrVal: 154.4
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 6
      lower_a: 253.8
      upper_a: 308.8
      StrVal: 135.47
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 7
      lower_a: 198.8
      upper_a: 253.8
      StrVal: 99.4
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 8
      lower_a: 143.8
      upper_a: 198.8
      StrVal: 71.9
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 9
      lower_a: 88.8
      upper_a: 143.8
      StrVal: 50.0
      TmMult: 0.025
      curve: standard inverse/IEC
    selection:
    - lines_out:
      - L24
      sources_out:
      - S2
      min_fault_a: 583.8
      floor_a: 207.33
      blind: false
      sGroup: 1
    - lines_out:
      - L23
      sources_out:
      - S2
      min_fault_a: 568.42
      floor_a: 281.95
      blind: false
      sGroup: 1
    - lines_out:
      - L24
      sources_out:
      - S3
      min_fault_a: 554.2
      floor_a: 198.94
      blind: false
      sGroup: 1
    - lines_out:
      - L24
      sources_out: []
      min_fault_a: 541.22
      floor_a: 201.19
      blind: false
      sGroup: 1
    - lines_out:
      - L23
      sources_out: []
      min_fault_a: 530.59
      floor_a: 259.48
      blind: false
      sGroup: 1
    - lines_out:
      - L12
      sources_out:
      - S2
      min_fault_a: 524.66
      floor_a: 299.32
      blind: false
      sGroup: 2
    - lines_out:
      - L45
      sources_out:
      - S2
      min_fault_a: 524.23
      floor_a: 88.21
      blind: false
      sGroup: 2
    - lines_out:
      - L45
      sources_out:
      - S3
      min_fault_a: 510.98
      floor_a: 109.08
      blind: false
      sGroup: 2
    - lines_out:
      - L12
      sources_out:
      - S3
      min_fault_a: 503.14
      floor_a: 262.72
      blind: false
      sGroup: 2
    - lines_out:
      - L47
      sources_out:
      - S2
      min_fault_a: 498.78
      floor_a: 50.0
      blind: false
      sGroup: 2
    - lines_out:
      - L24
      sources_out:
      - S8
      min_fault_a: 498.52
      floor_a: 191.59
      blind: false
      sGroup: 2
    - lines_out:
      - L611
      sources_out:
      - S2
      min_fault_a: 493.47
      floor_a: 50.0
      blind: false
      sGroup: 2
    - lines_out:
      - L1314
      sources_out:
      - S2
      min_fault_a: 492.42
      floor_a: 50.0
      blind: false
      sGroup: 2
    - lines_out:
      - L23
      sources_out:
      - S8
      min_fault_a: 491.02
      floor_a: 260.13
      blind: false
      sGroup: 2
    - lines_out:
      - L1011
      sources_out:
      - S2
      min_fault_a: 489.84
      floor_a: 50.0
      blind: false
      sGroup: 2
    - lines_out:
      - L34
      sources_out:
      - S3
      min_fault_a: 487.46
      floor_a: 98.37
      blind: false
      sGroup: 2
    - lines_out:
      - L914
      sources_out:
      - S2
      min_fault_a: 483.69
      floor_a: 50.0
      blind: false
      sGroup: 2
    - lines_out:
      - L613
      sources_out:
      - S2
      min_fault_a: 482.82
      floor_a: 50.0
      blind: false
      sGroup: 2
    - lines_out:
      - L49
      sources_out:
      - S2
      min_fault_a: 481.22
      floor_a: 50.0
      blind: false
      sGroup: 2
    - lines_out:
      - L45
      sources_out: []
      min_fault_a: 480.97
      floor_a: 113.04
      blind: false
      sGroup: 2
    - lines_out:
      - L23
      sources_out:
      - S3
      min_fault_a: 479.75
      floor_a: 291.35
      blind: false
      sGroup: 2
    - lines_out:
      - L1213
      sources_out:
      - S2
      min_fault_a: 479.65
      floor_a: 50.0
      blind: false
      sGroup: 2
    - lines_out:
      - L910
      sources_out:
      - S2
      min_fault_a: 479.33
      floor_a: 50.0
      blind: false
      sGroup: 2
    - lines_out:
      - L612
      sources_out:
      - S2
      min_fault_a: 479.07
      floor_a: 50.0
      blind: false
      sGroup: 2
    - lines_out:
      - L79
      sources_out:
      - S2
      min_fault_a: 479.06
      floor_a: 50.0
      blind: false
      sGroup: 2
    - lines_out: []
      sources_out:
      - S2
      min_fault_a: 479.01
      floor_a: 95.42
      blind: false
      sGroup: 2
    - lines_out:
      - L45
      sources_out:
      - S8
      min_fault_a: 478.06
      floor_a: 114.05
      blind: false
      sGroup: 2
    - lines_out:
      - L47
      sources_out:
      - S3
      min_fault_a: 477.64
      floor_a: 50.0
      blind: false
      sGroup: 2
    - lines_out:
      - L34
      sources_out:
      - S2
      min_fault_a: 476.02
      floor_a: 72.94
      blind: false
      sGroup: 2
    - lines_out:
      - L78
      sources_out:
      - S2
      min_fault_a: 469.64
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out:
      - L611
      sources_out:
      - S3
      min_fault_a: 465.16
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out:
      - L1314
      sources_out:
      - S3
      min_fault_a: 463.65
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out:
      - L47
      sources_out: []
      min_fault_a: 463.5
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out:
      - L1011
      sources_out:
      - S3
      min_fault_a: 460.95
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out:
      - L611
      sources_out: []
      min_fault_a: 456.69
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out:
      - L1314
      sources_out: []
      min_fault_a: 456.45
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out:
      - L1011
      sources_out: []
      min_fault_a: 454.57
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out:
      - L12
      sources_out:
      - S8
      min_fault_a: 454.26
      floor_a: 269.63
      blind: false
      sGroup: 3
    - lines_out:
      - L613
      sources_out:
      - S3
      min_fault_a: 453.75
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out:
      - L914
      sources_out:
      - S3
      min_fault_a: 452.86
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out:
      - L23
      sources_out:
      - S6
      min_fault_a: 452.53
      floor_a: 262.52
      blind: false
      sGroup: 3
    - lines_out:
      - L79
      sources_out:
      - S3
      min_fault_a: 452.18
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out:
      - L611
      sources_out:
      - S8
      min_fault_a: 451.36
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out:
      - L49
      sources_out:
      - S3
      min_fault_a: 451.23
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out:
      - L1314
      sources_out:
      - S8
      min_fault_a: 450.17
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out:
      - L1213
      sources_out:
      - S3
      min_fault_a: 449.68
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out:
      - L612
      sources_out:
      - S3
      min_fault_a: 449.52
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out: []
      sources_out:
      - S3
      min_fault_a: 449.44
      floor_a: 141.04
      blind: false
      sGroup: 3
    - lines_out:
      - L910
      sources_out:
      - S3
      min_fault_a: 448.87
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out:
      - L914
      sources_out: []
      min_fault_a: 447.66
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out:
      - L613
      sources_out: []
      min_fault_a: 447.28
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out:
      - L1011
      sources_out:
      - S8
      min_fault_a: 446.89
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out:
      - L56
      sources_out:
      - S2
      min_fault_a: 445.39
      floor_a: 94.23
      blind: false
      sGroup: 3
    - lines_out:
      - L49
      sources_out: []
      min_fault_a: 444.38
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out:
      - L1213
      sources_out: []
      min_fault_a: 444.16
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out:
      - L78
      sources_out:
      - S3
      min_fault_a: 443.91
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out:
      - L79
      sources_out: []
      min_fault_a: 443.26
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out:
      - L910
      sources_out: []
      min_fault_a: 443.06
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out:
      - L612
      sources_out: []
      min_fault_a: 442.69
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out: []
      sources_out: []
      min_fault_a: 442.64
      floor_a: 115.15
      blind: false
      sGroup: 3
    - lines_out:
      - L12
      sources_out: []
      min_fault_a: 442.33
      floor_a: 296.07
      blind: false
      sGroup: 3
    - lines_out:
      - L613
      sources_out:
      - S8
      min_fault_a: 440.08
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out:
      - L914
      sources_out:
      - S8
      min_fault_a: 439.64
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out:
      - L47
      sources_out:
      - S8
      min_fault_a: 438.71
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out:
      - L45
      sources_out:
      - S6
      min_fault_a: 438.55
      floor_a: 130.61
      blind: false
      sGroup: 3
    - lines_out:
      - L34
      sources_out: []
      min_fault_a: 437.62
      floor_a: 95.28
      blind: false
      sGroup: 3
    - lines_out:
      - L12
      sources_out:
      - S6
      min_fault_a: 437.31
      floor_a: 209.64
      blind: false
      sGroup: 3
    - lines_out:
      - L49
      sources_out:
      - S8
      min_fault_a: 436.04
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out:
      - L1213
      sources_out:
      - S8
      min_fault_a: 435.9
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out:
      - L612
      sources_out:
      - S8
      min_fault_a: 435.74
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out:
      - L910
      sources_out:
      - S8
      min_fault_a: 434.67
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out:
      - L78
      sources_out: []
      min_fault_a: 434.28
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out:
      - L78
      sources_out:
      - S8
      min_fault_a: 434.28
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out: []
      sources_out:
      - S8
      min_fault_a: 434.28
      floor_a: 107.67
      blind: false
      sGroup: 3
    - lines_out:
      - L79
      sources_out:
      - S8
      min_fault_a: 433.58
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out:
      - L24
      sources_out:
      - S6
      min_fault_a: 430.23
      floor_a: 191.93
      blind: false
      sGroup: 3
    - lines_out:
      - L56
      sources_out:
      - S3
      min_fault_a: 427.91
      floor_a: 99.23
      blind: false
      sGroup: 3
    - lines_out:
      - L56
      sources_out:
      - S8
      min_fault_a: 420.31
      floor_a: 103.86
      blind: false
      sGroup: 3
    - lines_out:
      - L34
      sources_out:
      - S8
      min_fault_a: 418.33
      floor_a: 96.63
      blind: false
      sGroup: 4
    - lines_out:
      - L47
      sources_out:
      - S6
      min_fault_a: 408.59
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L56
      sources_out: []
      min_fault_a: 406.79
      floor_a: 106.67
      blind: false
      sGroup: 4
    - lines_out:
      - L56
      sources_out:
      - S6
      min_fault_a: 402.48
      floor_a: 109.75
      blind: false
      sGroup: 4
    - lines_out:
      - L1314
      sources_out:
      - S6
      min_fault_a: 388.93
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L1011
      sources_out:
      - S6
      min_fault_a: 388.3
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L611
      sources_out:
      - S6
      min_fault_a: 387.49
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L79
      sources_out:
      - S6
      min_fault_a: 387.19
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L914
      sources_out:
      - S6
      min_fault_a: 384.83
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L613
      sources_out:
      - S6
      min_fault_a: 384.68
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L1213
      sources_out:
      - S6
      min_fault_a: 383.98
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L612
      sources_out:
      - S6
      min_fault_a: 383.8
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out: []
      sources_out:
      - S6
      min_fault_a: 383.68
      floor_a: 70.88
      blind: false
      sGroup: 4
    - lines_out:
      - L910
      sources_out:
      - S6
      min_fault_a: 382.75
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L49
      sources_out:
      - S6
      min_fault_a: 378.83
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L78
      sources_out:
      - S6
      min_fault_a: 375.79
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L34
      sources_out:
      - S6
      min_fault_a: 359.66
      floor_a: 105.56
      blind: false
      sGroup: 5
    - lines_out:
      - L24
      sources_out:
      - S1
      min_fault_a: 287.38
      floor_a: 104.65
      blind: false
      sGroup: 6
    - lines_out:
      - L23
      sources_out:
      - S1
      min_fault_a: 277.42
      floor_a: 135.47
      blind: false
      sGroup: 6
    - lines_out:
      - L12
      sources_out:
      - S1
      min_fault_a: 274.94
      floor_a: 117.29
      blind: false
      sGroup: 6
    - lines_out:
      - L15
      sources_out:
      - S1
      min_fault_a: 274.92
      floor_a: 86.37
      blind: false
      sGroup: 6
    - lines_out:
      - L15
      sources_out:
      - S2
      min_fault_a: 274.17
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L15
      sources_out: []
      min_fault_a: 274.09
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L611
      sources_out:
      - S1
      min_fault_a: 233.68
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L1314
      sources_out:
      - S1
      min_fault_a: 231.67
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L1011
      sources_out:
      - S1
      min_fault_a: 230.52
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L15
      sources_out:
      - S8
      min_fault_a: 228.7
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L613
      sources_out:
      - S1
      min_fault_a: 226.63
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L1213
      sources_out:
      - S1
      min_fault_a: 224.3
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out: []
      sources_out:
      - S1
      min_fault_a: 223.83
      floor_a: 61.56
      blind: false
      sGroup: 7
    - lines_out:
      - L612
      sources_out:
      - S1
      min_fault_a: 223.65
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L914
      sources_out:
      - S1
      min_fault_a: 223.26
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L49
      sources_out:
      - S1
      min_fault_a: 221.08
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L910
      sources_out:
      - S1
      min_fault_a: 220.86
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L15
      sources_out:
      - S3
      min_fault_a: 218.76
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L47
      sources_out:
      - S1
      min_fault_a: 216.31
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L79
      sources_out:
      - S1
      min_fault_a: 215.84
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L34
      sources_out:
      - S1
      min_fault_a: 201.42
      floor_a: 83.01
      blind: false
      sGroup: 7
    - lines_out:
      - L45
      sources_out:
      - S1
      min_fault_a: 191.66
      floor_a: 67.91
      blind: false
      sGroup: 8
    - lines_out:
      - L78
      sources_out:
      - S1
      min_fault_a: 186.19
      floor_a: 50.0
      blind: false
      sGroup: 8
    - lines_out:
      - L56
      sources_out:
      - S1
      min_fault_a: 107.61
      floor_a: 50.0
      blind: false
      sGroup: 9
    - lines_out:
      - L15
      sources_out:
      - S6
      min_fault_a: 101.9
      floor_a: 50.0
      blind: false
      sGroup: 9
  R54:
    relay: R54
    width_a: 55.0
    groups:
    - sGroup: 1
      lower_a: 513.82
      upper_a: 568.82
      StrVal: 475.3
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 2
      lower_a: 458.82
      upper_a: 513.82
      StrVal: 455.65
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 3
      lower_a: 403.82
      upper_a: 458.82
      StrVal: 369.66
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 4
      lower_a: 348.82
      upper_a: 403.82
      StrVal: 254.13
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 5
      lower_a: 293.82
      upper_a: 348.82
      StrVal: 146.91
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 6
      lower_a: 238.82
      upper_a: 293.82
      StrVal: 155.62
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 7
      lower_a: 183.82
      upper_a: 238.82
      StrVal: 127.19
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 8
      lower_a: 128.82
      upper_a: 183.82
      StrVal: 64.41
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 9
      lower_a: 486.47
      upper_a: 541.47
      StrVal: 486.47
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 10
      lower_a: 495.86
      upper_a: 550.86
      StrVal: 495.86
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 11
      lower_a: 548.41
      upper_a: 603.41
      StrVal: 548.41
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 12
      lower_a: 557.09
      upper_a: 612.09
      StrVal: 557.09
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 13
      lower_a: 560.19
      upper_a: 615.19
      StrVal: 560.19
      TmMult: 0.025
      curve: standard inverse/IEC
    selection:
    - lines_out:
      - L56
      sources_out:
      - S6
      min_fault_a: 568.82
      floor_a: 409.05
      blind: false
      sGroup: 1
    - lines_out:
      - L24
      sources_out:
      - S3
      min_fault_a: 544.55
      floor_a: 411.29
      blind: false
      sGroup: 1
    - lines_out:
      - L24
      sources_out:
      - S6
      min_fault_a: 531.5
      floor_a: 400.41
      blind: false
      sGroup: 1
    - lines_out:
      - L24
      sources_out:
      - S8
      min_fault_a: 528.27
      floor_a: 421.63
      blind: false
      sGroup: 1
    - lines_out:
      - L34
      sources_out:
      - S8
      min_fault_a: 526.67
      floor_a: 464.01
      blind: false
      sGroup: 1
    - lines_out:
      - L24
      sources_out:
      - S2
      min_fault_a: 524.64
      floor_a: 420.87
      blind: false
      sGroup: 1
    - lines_out:
      - L34
      sources_out:
      - S6
      min_fault_a: 524.27
      floor_a: 469.51
      blind: false
      sGroup: 1
    - lines_out:
      - L23
      sources_out:
      - S3
      min_fault_a: 523.24
      floor_a: 326.74
      blind: false
      sGroup: 1
    - lines_out:
      - L34
      sources_out:
      - S2
      min_fault_a: 522.7
      floor_a: 475.3
      blind: false
      sGroup: 1
    - lines_out:
      - L611
      sources_out:
      - S3
      min_fault_a: 521.55
      floor_a: 288.17
      blind: false
      sGroup: 1
    - lines_out:
      - L1314
      sources_out:
      - S3
      min_fault_a: 517.26
      floor_a: 278.93
      blind: false
      sGroup: 1
    - lines_out:
      - L47
      sources_out:
      - S3
      min_fault_a: 516.9
      floor_a: 560.19
      blind: true
      sGroup: 13
    - lines_out:
      - L78
      sources_out:
      - S3
      min_fault_a: 513.85
      floor_a: 149.48
      blind: false
      sGroup: 1
    - lines_out:
      - L56
      sources_out:
      - S3
      min_fault_a: 511.66
      floor_a: 402.85
      blind: false
      sGroup: 2
    - lines_out:
      - L1011
      sources_out:
      - S3
      min_fault_a: 511.31
      floor_a: 283.4
      blind: false
      sGroup: 2
    - lines_out:
      - L611
      sources_out:
      - S8
      min_fault_a: 508.2
      floor_a: 297.55
      blind: false
      sGroup: 2
    - lines_out:
      - L1314
      sources_out:
      - S8
      min_fault_a: 502.91
      floor_a: 289.79
      blind: false
      sGroup: 2
    - lines_out:
      - L34
      sources_out:
      - S3
      min_fault_a: 502.41
      floor_a: 486.47
      blind: true
      sGroup: 9
    - lines_out:
      - L611
      sources_out:
      - S2
      min_fault_a: 502.17
      floor_a: 288.17
      blind: false
      sGroup: 2
    - lines_out:
      - L914
      sources_out:
      - S3
      min_fault_a: 502.12
      floor_a: 369.67
      blind: false
      sGroup: 2
    - lines_out:
      - L47
      sources_out:
      - S2
      min_fault_a: 500.9
      floor_a: 548.41
      blind: true
      sGroup: 11
    - lines_out:
      - L56
      sources_out:
      - S8
      min_fault_a: 500.87
      floor_a: 430.88
      blind: false
      sGroup: 2
    - lines_out:
      - L49
      sources_out:
      - S3
      min_fault_a: 499.24
      floor_a: 492.8
      blind: true
      sGroup: 10
    - lines_out:
      - L613
      sources_out:
      - S3
      min_fault_a: 498.59
      floor_a: 280.75
      blind: false
      sGroup: 2
    - lines_out:
      - L1011
      sources_out:
      - S8
      min_fault_a: 497.85
      floor_a: 297.52
      blind: false
      sGroup: 2
    - lines_out:
      - L1314
      sources_out:
      - S2
      min_fault_a: 497.77
      floor_a: 289.94
      blind: false
      sGroup: 2
    - lines_out:
      - L25
      sources_out:
      - S3
      min_fault_a: 495.66
      floor_a: 247.55
      blind: false
      sGroup: 2
    - lines_out:
      - L34
      sources_out: []
      min_fault_a: 495.48
      floor_a: 461.96
      blind: true
      sGroup: 1
    - lines_out:
      - L78
      sources_out:
      - S2
      min_fault_a: 494.8
      floor_a: 78.31
      blind: false
      sGroup: 2
    - lines_out:
      - L910
      sources_out:
      - S3
      min_fault_a: 494.24
      floor_a: 373.16
      blind: false
      sGroup: 2
    - lines_out:
      - L1011
      sources_out:
      - S2
      min_fault_a: 492.08
      floor_a: 298.68
      blind: false
      sGroup: 2
    - lines_out:
      - L78
      sources_out:
      - S6
      min_fault_a: 491.94
      floor_a: 101.6
      blind: false
      sGroup: 2
    - lines_out:
      - L24
      sources_out: []
      min_fault_a: 491.11
      floor_a: 425.6
      blind: false
      sGroup: 2
    - lines_out:
      - L612
      sources_out:
      - S3
      min_fault_a: 490.83
      floor_a: 279.0
      blind: false
      sGroup: 2
    - lines_out:
      - L56
      sources_out:
      - S2
      min_fault_a: 489.9
      floor_a: 425.35
      blind: false
      sGroup: 2
    - lines_out:
      - L1213
      sources_out:
      - S3
      min_fault_a: 489.55
      floor_a: 271.6
      blind: false
      sGroup: 2
    - lines_out:
      - L47
      sources_out:
      - S6
      min_fault_a: 489.17
      floor_a: 554.21
      blind: true
      sGroup: 12
    - lines_out:
      - L914
      sources_out:
      - S8
      min_fault_a: 488.83
      floor_a: 369.85
      blind: false
      sGroup: 2
    - lines_out: []
      sources_out:
      - S3
      min_fault_a: 487.22
      floor_a: 455.02
      blind: false
      sGroup: 2
    - lines_out:
      - L47
      sources_out:
      - S8
      min_fault_a: 485.55
      floor_a: 557.09
      blind: true
      sGroup: 12
    - lines_out:
      - L613
      sources_out:
      - S8
      min_fault_a: 484.03
      floor_a: 291.3
      blind: false
      sGroup: 2
    - lines_out:
      - L914
      sources_out:
      - S2
      min_fault_a: 483.72
      floor_a: 361.76
      blind: false
      sGroup: 2
    - lines_out:
      - L910
      sources_out:
      - S8
      min_fault_a: 480.84
      floor_a: 372.36
      blind: false
      sGroup: 2
    - lines_out:
      - L49
      sources_out:
      - S8
      min_fault_a: 480.42
      floor_a: 482.14
      blind: true
      sGroup: 9
    - lines_out:
      - L49
      sources_out:
      - S2
      min_fault_a: 480.28
      floor_a: 472.78
      blind: true
      sGroup: 1
    - lines_out:
      - L611
      sources_out: []
      min_fault_a: 480.12
      floor_a: 306.29
      blind: false
      sGroup: 2
    - lines_out:
      - L613
      sources_out:
      - S2
      min_fault_a: 480.01
      floor_a: 281.73
      blind: false
      sGroup: 2
    - lines_out:
      - L611
      sources_out:
      - S6
      min_fault_a: 479.95
      floor_a: 338.53
      blind: false
      sGroup: 2
    - lines_out:
      - L79
      sources_out:
      - S3
      min_fault_a: 478.15
      floor_a: 455.65
      blind: false
      sGroup: 2
    - lines_out:
      - L612
      sources_out:
      - S8
      min_fault_a: 477.02
      floor_a: 290.87
      blind: false
      sGroup: 2
    - lines_out:
      - L1314
      sources_out:
      - S6
      min_fault_a: 475.73
      floor_a: 313.95
      blind: false
      sGroup: 2
    - lines_out:
      - L47
      sources_out: []
      min_fault_a: 475.15
      floor_a: 546.92
      blind: true
      sGroup: 11
    - lines_out:
      - L910
      sources_out:
      - S2
      min_fault_a: 475.03
      floor_a: 364.26
      blind: false
      sGroup: 2
    - lines_out:
      - L23
      sources_out:
      - S8
      min_fault_a: 475.02
      floor_a: 321.98
      blind: false
      sGroup: 2
    - lines_out:
      - L1213
      sources_out:
      - S8
      min_fault_a: 474.87
      floor_a: 283.31
      blind: false
      sGroup: 2
    - lines_out:
      - L1314
      sources_out: []
      min_fault_a: 474.28
      floor_a: 293.29
      blind: false
      sGroup: 2
    - lines_out:
      - L25
      sources_out:
      - S2
      min_fault_a: 473.88
      floor_a: 247.87
      blind: false
      sGroup: 2
    - lines_out:
      - L1011
      sources_out:
      - S6
      min_fault_a: 473.77
      floor_a: 314.63
      blind: false
      sGroup: 2
    - lines_out:
      - L78
      sources_out: []
      min_fault_a: 472.51
      floor_a: 50.0
      blind: false
      sGroup: 2
    - lines_out:
      - L78
      sources_out:
      - S8
      min_fault_a: 472.51
      floor_a: 55.94
      blind: false
      sGroup: 2
    - lines_out: []
      sources_out:
      - S8
      min_fault_a: 472.51
      floor_a: 454.93
      blind: false
      sGroup: 2
    - lines_out:
      - L612
      sources_out:
      - S2
      min_fault_a: 472.4
      floor_a: 280.89
      blind: false
      sGroup: 2
    - lines_out:
      - L79
      sources_out:
      - S8
      min_fault_a: 470.5
      floor_a: 455.46
      blind: false
      sGroup: 2
    - lines_out:
      - L1213
      sources_out:
      - S2
      min_fault_a: 470.36
      floor_a: 273.75
      blind: false
      sGroup: 2
    - lines_out:
      - L23
      sources_out:
      - S2
      min_fault_a: 470.28
      floor_a: 325.54
      blind: false
      sGroup: 2
    - lines_out:
      - L914
      sources_out:
      - S6
      min_fault_a: 469.85
      floor_a: 382.2
      blind: false
      sGroup: 2
    - lines_out:
      - L23
      sources_out:
      - S6
      min_fault_a: 469.46
      floor_a: 300.55
      blind: false
      sGroup: 2
    - lines_out:
      - L613
      sources_out:
      - S6
      min_fault_a: 469.2
      floor_a: 323.55
      blind: false
      sGroup: 2
    - lines_out:
      - L1011
      sources_out: []
      min_fault_a: 468.77
      floor_a: 296.86
      blind: false
      sGroup: 2
    - lines_out: []
      sources_out:
      - S2
      min_fault_a: 468.08
      floor_a: 441.59
      blind: false
      sGroup: 2
    - lines_out:
      - L910
      sources_out:
      - S6
      min_fault_a: 467.44
      floor_a: 384.6
      blind: false
      sGroup: 2
    - lines_out:
      - L612
      sources_out:
      - S6
      min_fault_a: 466.35
      floor_a: 320.62
      blind: false
      sGroup: 2
    - lines_out:
      - L25
      sources_out:
      - S8
      min_fault_a: 465.0
      floor_a: 257.34
      blind: false
      sGroup: 2
    - lines_out:
      - L49
      sources_out:
      - S6
      min_fault_a: 464.94
      floor_a: 495.86
      blind: true
      sGroup: 10
    - lines_out:
      - L1213
      sources_out:
      - S6
      min_fault_a: 464.92
      floor_a: 294.09
      blind: false
      sGroup: 2
    - lines_out: []
      sources_out:
      - S6
      min_fault_a: 464.11
      floor_a: 464.21
      blind: true
      sGroup: 1
    - lines_out:
      - L56
      sources_out: []
      min_fault_a: 461.34
      floor_a: 442.59
      blind: false
      sGroup: 2
    - lines_out:
      - L914
      sources_out: []
      min_fault_a: 460.16
      floor_a: 367.38
      blind: false
      sGroup: 2
    - lines_out:
      - L12
      sources_out:
      - S3
      min_fault_a: 460.0
      floor_a: 253.36
      blind: false
      sGroup: 2
    - lines_out:
      - L79
      sources_out:
      - S2
      min_fault_a: 459.77
      floor_a: 442.34
      blind: false
      sGroup: 2
    - lines_out:
      - L613
      sources_out: []
      min_fault_a: 457.68
      floor_a: 301.36
      blind: false
      sGroup: 3
    - lines_out:
      - L49
      sources_out: []
      min_fault_a: 456.81
      floor_a: 471.52
      blind: true
      sGroup: 1
    - lines_out:
      - L79
      sources_out:
      - S6
      min_fault_a: 454.81
      floor_a: 462.4
      blind: true
      sGroup: 1
    - lines_out:
      - L910
      sources_out: []
      min_fault_a: 452.66
      floor_a: 369.66
      blind: false
      sGroup: 3
    - lines_out:
      - L612
      sources_out: []
      min_fault_a: 450.34
      floor_a: 299.46
      blind: false
      sGroup: 3
    - lines_out:
      - L1213
      sources_out: []
      min_fault_a: 448.98
      floor_a: 291.66
      blind: false
      sGroup: 3
    - lines_out:
      - L25
      sources_out:
      - S6
      min_fault_a: 447.85
      floor_a: 268.96
      blind: false
      sGroup: 3
    - lines_out: []
      sources_out: []
      min_fault_a: 446.83
      floor_a: 443.1
      blind: true
      sGroup: 2
    - lines_out:
      - L23
      sources_out: []
      min_fault_a: 445.76
      floor_a: 323.17
      blind: false
      sGroup: 3
    - lines_out:
      - L25
      sources_out: []
      min_fault_a: 440.8
      floor_a: 258.69
      blind: false
      sGroup: 3
    - lines_out:
      - L12
      sources_out:
      - S2
      min_fault_a: 439.33
      floor_a: 252.29
      blind: false
      sGroup: 3
    - lines_out:
      - L79
      sources_out: []
      min_fault_a: 436.27
      floor_a: 444.71
      blind: true
      sGroup: 2
    - lines_out:
      - L12
      sources_out:
      - S6
      min_fault_a: 435.76
      floor_a: 251.48
      blind: false
      sGroup: 3
    - lines_out:
      - L12
      sources_out:
      - S8
      min_fault_a: 433.18
      floor_a: 253.1
      blind: false
      sGroup: 3
    - lines_out:
      - L12
      sources_out: []
      min_fault_a: 399.42
      floor_a: 254.13
      blind: false
      sGroup: 4
    - lines_out:
      - L24
      sources_out:
      - S1
      min_fault_a: 347.6
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L34
      sources_out:
      - S1
      min_fault_a: 268.03
      floor_a: 100.26
      blind: false
      sGroup: 6
    - lines_out:
      - L611
      sources_out:
      - S1
      min_fault_a: 267.4
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L15
      sources_out:
      - S8
      min_fault_a: 267.09
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L15
      sources_out:
      - S3
      min_fault_a: 263.57
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L1314
      sources_out:
      - S1
      min_fault_a: 259.52
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L15
      sources_out:
      - S2
      min_fault_a: 258.5
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L15
      sources_out: []
      min_fault_a: 258.15
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L1011
      sources_out:
      - S1
      min_fault_a: 255.19
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L47
      sources_out:
      - S1
      min_fault_a: 254.59
      floor_a: 155.62
      blind: false
      sGroup: 6
    - lines_out:
      - L613
      sources_out:
      - S1
      min_fault_a: 245.93
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L914
      sources_out:
      - S1
      min_fault_a: 244.3
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L49
      sources_out:
      - S1
      min_fault_a: 243.78
      floor_a: 131.74
      blind: false
      sGroup: 6
    - lines_out:
      - L612
      sources_out:
      - S1
      min_fault_a: 238.55
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L910
      sources_out:
      - S1
      min_fault_a: 237.0
      floor_a: 52.33
      blind: false
      sGroup: 7
    - lines_out:
      - L1213
      sources_out:
      - S1
      min_fault_a: 236.61
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out: []
      sources_out:
      - S1
      min_fault_a: 234.61
      floor_a: 127.19
      blind: false
      sGroup: 7
    - lines_out:
      - L12
      sources_out:
      - S1
      min_fault_a: 233.26
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L15
      sources_out:
      - S1
      min_fault_a: 233.24
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L78
      sources_out:
      - S1
      min_fault_a: 227.73
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L25
      sources_out:
      - S1
      min_fault_a: 225.58
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L23
      sources_out:
      - S1
      min_fault_a: 219.64
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L79
      sources_out:
      - S1
      min_fault_a: 219.62
      floor_a: 101.55
      blind: false
      sGroup: 7
    - lines_out:
      - L15
      sources_out:
      - S6
      min_fault_a: 202.59
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L56
      sources_out:
      - S1
      min_fault_a: 170.96
      floor_a: 50.0
      blind: false
      sGroup: 8
  R56:
    relay: R56
    width_a: 80.0
    groups:
    - sGroup: 1
      lower_a: 755.28
      upper_a: 835.28
      StrVal: 727.99
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 2
      lower_a: 675.28
      upper_a: 755.28
      StrVal: 479.21
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 3
      lower_a: 595.28
      upper_a: 675.28
      StrVal: 536.93
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 4
      lower_a: 515.28
      upper_a: 595.28
      StrVal: 505.69
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 5
      lower_a: 435.28
      upper_a: 515.28
      StrVal: 381.74
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 6
      lower_a: 355.28
      upper_a: 435.28
      StrVal: 314.9
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 7
      lower_a: 275.28
      upper_a: 355.28
      StrVal: 177.51
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 8
      lower_a: 639.83
      upper_a: 719.83
      StrVal: 639.83
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 9
      lower_a: 760.4
      upper_a: 840.4
      StrVal: 760.4
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 10
      lower_a: 793.31
      upper_a: 873.31
      StrVal: 793.31
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 11
      lower_a: 826.13
      upper_a: 906.13
      StrVal: 826.13
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 12
      lower_a: 858.7
      upper_a: 938.7
      StrVal: 858.7
      TmMult: 0.025
      curve: standard inverse/IEC
    selection:
    - lines_out:
      - L79
      sources_out:
      - S6
      min_fault_a: 835.28
      floor_a: 531.72
      blind: false
      sGroup: 1
    - lines_out:
      - L914
      sources_out:
      - S6
      min_fault_a: 808.12
      floor_a: 658.09
      blind: false
      sGroup: 1
    - lines_out:
      - L1314
      sources_out:
      - S6
      min_fault_a: 799.78
      floor_a: 760.4
      blind: true
      sGroup: 9
    - lines_out:
      - L47
      sources_out:
      - S6
      min_fault_a: 781.93
      floor_a: 454.36
      blind: false
      sGroup: 1
    - lines_out:
      - L1011
      sources_out:
      - S6
      min_fault_a: 777.53
      floor_a: 727.99
      blind: false
      sGroup: 1
    - lines_out:
      - L910
      sources_out:
      - S6
      min_fault_a: 775.64
      floor_a: 648.77
      blind: false
      sGroup: 1
    - lines_out:
      - L611
      sources_out:
      - S6
      min_fault_a: 769.71
      floor_a: 839.53
      blind: true
      sGroup: 12
    - lines_out:
      - L49
      sources_out:
      - S6
      min_fault_a: 724.52
      floor_a: 479.21
      blind: false
      sGroup: 2
    - lines_out:
      - L34
      sources_out:
      - S6
      min_fault_a: 723.25
      floor_a: 356.54
      blind: false
      sGroup: 2
    - lines_out:
      - L24
      sources_out:
      - S6
      min_fault_a: 718.39
      floor_a: 360.41
      blind: false
      sGroup: 2
    - lines_out:
      - L45
      sources_out:
      - S6
      min_fault_a: 711.5
      floor_a: 417.43
      blind: false
      sGroup: 2
    - lines_out:
      - L78
      sources_out:
      - S6
      min_fault_a: 707.38
      floor_a: 375.88
      blind: false
      sGroup: 2
    - lines_out:
      - L613
      sources_out:
      - S6
      min_fault_a: 693.36
      floor_a: 858.7
      blind: true
      sGroup: 12
    - lines_out:
      - L612
      sources_out:
      - S6
      min_fault_a: 678.85
      floor_a: 858.44
      blind: true
      sGroup: 12
    - lines_out:
      - L1213
      sources_out:
      - S6
      min_fault_a: 677.96
      floor_a: 821.78
      blind: true
      sGroup: 11
    - lines_out: []
      sources_out:
      - S6
      min_fault_a: 673.17
      floor_a: 822.89
      blind: true
      sGroup: 11
    - lines_out:
      - L79
      sources_out: []
      min_fault_a: 663.55
      floor_a: 531.39
      blind: false
      sGroup: 3
    - lines_out:
      - L23
      sources_out:
      - S6
      min_fault_a: 662.54
      floor_a: 311.91
      blind: false
      sGroup: 3
    - lines_out:
      - L12
      sources_out:
      - S6
      min_fault_a: 653.1
      floor_a: 333.26
      blind: false
      sGroup: 3
    - lines_out:
      - L47
      sources_out:
      - S8
      min_fault_a: 651.17
      floor_a: 507.19
      blind: false
      sGroup: 3
    - lines_out:
      - L79
      sources_out:
      - S2
      min_fault_a: 650.68
      floor_a: 530.44
      blind: false
      sGroup: 3
    - lines_out:
      - L79
      sources_out:
      - S8
      min_fault_a: 646.78
      floor_a: 536.93
      blind: false
      sGroup: 3
    - lines_out:
      - L25
      sources_out:
      - S6
      min_fault_a: 642.31
      floor_a: 293.15
      blind: false
      sGroup: 3
    - lines_out:
      - L79
      sources_out:
      - S3
      min_fault_a: 639.3
      floor_a: 533.2
      blind: false
      sGroup: 3
    - lines_out:
      - L914
      sources_out: []
      min_fault_a: 634.03
      floor_a: 620.44
      blind: true
      sGroup: 8
    - lines_out:
      - L914
      sources_out:
      - S8
      min_fault_a: 631.77
      floor_a: 633.32
      blind: true
      sGroup: 8
    - lines_out:
      - L1314
      sources_out: []
      min_fault_a: 625.85
      floor_a: 699.98
      blind: true
      sGroup: 1
    - lines_out:
      - L910
      sources_out:
      - S8
      min_fault_a: 622.05
      floor_a: 624.9
      blind: true
      sGroup: 8
    - lines_out:
      - L1314
      sources_out:
      - S8
      min_fault_a: 619.78
      floor_a: 724.57
      blind: true
      sGroup: 1
    - lines_out:
      - L1011
      sources_out:
      - S8
      min_fault_a: 614.11
      floor_a: 695.26
      blind: true
      sGroup: 1
    - lines_out:
      - L47
      sources_out: []
      min_fault_a: 612.78
      floor_a: 512.18
      blind: false
      sGroup: 3
    - lines_out:
      - L1011
      sources_out: []
      min_fault_a: 607.37
      floor_a: 669.29
      blind: true
      sGroup: 1
    - lines_out:
      - L910
      sources_out: []
      min_fault_a: 603.16
      floor_a: 612.61
      blind: true
      sGroup: 8
    - lines_out:
      - L914
      sources_out:
      - S2
      min_fault_a: 601.03
      floor_a: 634.08
      blind: true
      sGroup: 8
    - lines_out:
      - L611
      sources_out: []
      min_fault_a: 599.71
      floor_a: 780.64
      blind: true
      sGroup: 10
    - lines_out:
      - L49
      sources_out:
      - S8
      min_fault_a: 599.68
      floor_a: 527.93
      blind: false
      sGroup: 3
    - lines_out:
      - L1314
      sources_out:
      - S2
      min_fault_a: 598.93
      floor_a: 721.16
      blind: true
      sGroup: 1
    - lines_out:
      - L47
      sources_out:
      - S3
      min_fault_a: 597.79
      floor_a: 506.02
      blind: false
      sGroup: 3
    - lines_out:
      - L611
      sources_out:
      - S8
      min_fault_a: 597.63
      floor_a: 802.78
      blind: true
      sGroup: 11
    - lines_out:
      - L34
      sources_out:
      - S8
      min_fault_a: 596.59
      floor_a: 365.87
      blind: false
      sGroup: 3
    - lines_out:
      - L47
      sources_out:
      - S2
      min_fault_a: 592.13
      floor_a: 518.54
      blind: true
      sGroup: 3
    - lines_out:
      - L24
      sources_out:
      - S8
      min_fault_a: 589.76
      floor_a: 378.43
      blind: false
      sGroup: 4
    - lines_out:
      - L1314
      sources_out:
      - S3
      min_fault_a: 586.94
      floor_a: 734.07
      blind: true
      sGroup: 9
    - lines_out:
      - L910
      sources_out:
      - S2
      min_fault_a: 585.74
      floor_a: 625.9
      blind: true
      sGroup: 8
    - lines_out:
      - L914
      sources_out:
      - S3
      min_fault_a: 585.19
      floor_a: 639.83
      blind: true
      sGroup: 8
    - lines_out:
      - L45
      sources_out:
      - S8
      min_fault_a: 583.89
      floor_a: 497.22
      blind: false
      sGroup: 4
    - lines_out:
      - L1011
      sources_out:
      - S2
      min_fault_a: 577.5
      floor_a: 691.12
      blind: true
      sGroup: 1
    - lines_out:
      - L611
      sources_out:
      - S2
      min_fault_a: 574.89
      floor_a: 803.7
      blind: true
      sGroup: 11
    - lines_out:
      - L613
      sources_out:
      - S8
      min_fault_a: 571.16
      floor_a: 815.59
      blind: true
      sGroup: 11
    - lines_out:
      - L45
      sources_out:
      - S2
      min_fault_a: 569.26
      floor_a: 505.69
      blind: false
      sGroup: 4
    - lines_out:
      - L78
      sources_out:
      - S2
      min_fault_a: 569.18
      floor_a: 62.44
      blind: false
      sGroup: 4
    - lines_out:
      - L34
      sources_out: []
      min_fault_a: 568.1
      floor_a: 391.88
      blind: false
      sGroup: 4
    - lines_out:
      - L49
      sources_out:
      - S2
      min_fault_a: 565.97
      floor_a: 534.53
      blind: true
      sGroup: 3
    - lines_out:
      - L611
      sources_out:
      - S3
      min_fault_a: 564.11
      floor_a: 826.13
      blind: true
      sGroup: 11
    - lines_out:
      - L910
      sources_out:
      - S3
      min_fault_a: 561.96
      floor_a: 630.52
      blind: true
      sGroup: 8
    - lines_out:
      - L34
      sources_out:
      - S2
      min_fault_a: 561.74
      floor_a: 394.83
      blind: false
      sGroup: 4
    - lines_out:
      - L49
      sources_out: []
      min_fault_a: 560.36
      floor_a: 525.0
      blind: true
      sGroup: 3
    - lines_out:
      - L1011
      sources_out:
      - S3
      min_fault_a: 560.35
      floor_a: 702.02
      blind: true
      sGroup: 1
    - lines_out:
      - L1213
      sources_out:
      - S8
      min_fault_a: 559.94
      floor_a: 766.36
      blind: true
      sGroup: 10
    - lines_out:
      - L24
      sources_out: []
      min_fault_a: 559.64
      floor_a: 385.91
      blind: false
      sGroup: 4
    - lines_out:
      - L612
      sources_out:
      - S8
      min_fault_a: 559.09
      floor_a: 813.37
      blind: true
      sGroup: 11
    - lines_out:
      - L45
      sources_out:
      - S3
      min_fault_a: 554.7
      floor_a: 485.56
      blind: false
      sGroup: 4
    - lines_out:
      - L78
      sources_out: []
      min_fault_a: 554.0
      floor_a: 50.96
      blind: false
      sGroup: 4
    - lines_out:
      - L78
      sources_out:
      - S8
      min_fault_a: 554.0
      floor_a: 76.61
      blind: false
      sGroup: 4
    - lines_out: []
      sources_out:
      - S8
      min_fault_a: 554.0
      floor_a: 752.6
      blind: true
      sGroup: 9
    - lines_out:
      - L24
      sources_out:
      - S2
      min_fault_a: 550.03
      floor_a: 364.43
      blind: false
      sGroup: 4
    - lines_out:
      - L45
      sources_out: []
      min_fault_a: 548.85
      floor_a: 496.29
      blind: false
      sGroup: 4
    - lines_out:
      - L24
      sources_out:
      - S3
      min_fault_a: 547.73
      floor_a: 388.1
      blind: false
      sGroup: 4
    - lines_out:
      - L23
      sources_out:
      - S2
      min_fault_a: 543.72
      floor_a: 345.89
      blind: false
      sGroup: 4
    - lines_out:
      - L613
      sources_out:
      - S2
      min_fault_a: 542.35
      floor_a: 816.47
      blind: true
      sGroup: 11
    - lines_out:
      - L23
      sources_out:
      - S8
      min_fault_a: 542.3
      floor_a: 351.5
      blind: false
      sGroup: 4
    - lines_out:
      - L1213
      sources_out:
      - S2
      min_fault_a: 539.63
      floor_a: 768.95
      blind: true
      sGroup: 10
    - lines_out:
      - L612
      sources_out:
      - S2
      min_fault_a: 538.17
      floor_a: 816.3
      blind: true
      sGroup: 11
    - lines_out: []
      sources_out:
      - S2
      min_fault_a: 537.69
      floor_a: 754.57
      blind: true
      sGroup: 9
    - lines_out:
      - L78
      sources_out:
      - S3
      min_fault_a: 537.07
      floor_a: 81.68
      blind: false
      sGroup: 4
    - lines_out:
      - L613
      sources_out: []
      min_fault_a: 536.16
      floor_a: 793.31
      blind: true
      sGroup: 10
    - lines_out:
      - L49
      sources_out:
      - S3
      min_fault_a: 535.93
      floor_a: 526.5
      blind: true
      sGroup: 3
    - lines_out:
      - L25
      sources_out:
      - S8
      min_fault_a: 531.98
      floor_a: 339.02
      blind: false
      sGroup: 4
    - lines_out:
      - L612
      sources_out: []
      min_fault_a: 527.41
      floor_a: 788.91
      blind: true
      sGroup: 10
    - lines_out:
      - L1213
      sources_out: []
      min_fault_a: 526.34
      floor_a: 744.42
      blind: true
      sGroup: 9
    - lines_out:
      - L12
      sources_out:
      - S8
      min_fault_a: 526.29
      floor_a: 292.1
      blind: false
      sGroup: 4
    - lines_out: []
      sources_out: []
      min_fault_a: 523.52
      floor_a: 728.35
      blind: true
      sGroup: 9
    - lines_out:
      - L23
      sources_out:
      - S3
      min_fault_a: 523.08
      floor_a: 365.22
      blind: false
      sGroup: 4
    - lines_out:
      - L613
      sources_out:
      - S3
      min_fault_a: 516.58
      floor_a: 838.5
      blind: true
      sGroup: 12
    - lines_out:
      - L34
      sources_out:
      - S3
      min_fault_a: 514.39
      floor_a: 381.74
      blind: false
      sGroup: 5
    - lines_out:
      - L1213
      sources_out:
      - S3
      min_fault_a: 512.93
      floor_a: 784.44
      blind: true
      sGroup: 10
    - lines_out:
      - L612
      sources_out:
      - S3
      min_fault_a: 512.75
      floor_a: 836.08
      blind: true
      sGroup: 12
    - lines_out: []
      sources_out:
      - S3
      min_fault_a: 512.4
      floor_a: 772.49
      blind: true
      sGroup: 10
    - lines_out:
      - L23
      sources_out: []
      min_fault_a: 509.76
      floor_a: 372.51
      blind: false
      sGroup: 5
    - lines_out:
      - L25
      sources_out:
      - S2
      min_fault_a: 501.14
      floor_a: 325.65
      blind: false
      sGroup: 5
    - lines_out:
      - L12
      sources_out: []
      min_fault_a: 500.42
      floor_a: 292.62
      blind: false
      sGroup: 5
    - lines_out:
      - L12
      sources_out:
      - S2
      min_fault_a: 499.72
      floor_a: 290.5
      blind: false
      sGroup: 5
    - lines_out:
      - L25
      sources_out:
      - S3
      min_fault_a: 499.17
      floor_a: 331.62
      blind: false
      sGroup: 5
    - lines_out:
      - L25
      sources_out: []
      min_fault_a: 497.72
      floor_a: 330.55
      blind: false
      sGroup: 5
    - lines_out:
      - L12
      sources_out:
      - S3
      min_fault_a: 494.09
      floor_a: 290.97
      blind: false
      sGroup: 5
    - lines_out:
      - L15
      sources_out:
      - S6
      min_fault_a: 472.64
      floor_a: 258.19
      blind: false
      sGroup: 5
    - lines_out:
      - L79
      sources_out:
      - S1
      min_fault_a: 436.26
      floor_a: 72.0
      blind: false
      sGroup: 5
    - lines_out:
      - L914
      sources_out:
      - S1
      min_fault_a: 418.76
      floor_a: 146.97
      blind: false
      sGroup: 6
    - lines_out:
      - L910
      sources_out:
      - S1
      min_fault_a: 410.44
      floor_a: 141.54
      blind: false
      sGroup: 6
    - lines_out:
      - L1314
      sources_out:
      - S1
      min_fault_a: 407.29
      floor_a: 243.85
      blind: false
      sGroup: 6
    - lines_out:
      - L1011
      sources_out:
      - S1
      min_fault_a: 396.1
      floor_a: 233.66
      blind: false
      sGroup: 6
    - lines_out:
      - L49
      sources_out:
      - S1
      min_fault_a: 387.39
      floor_a: 54.6
      blind: false
      sGroup: 6
    - lines_out:
      - L611
      sources_out:
      - S1
      min_fault_a: 380.49
      floor_a: 298.2
      blind: false
      sGroup: 6
    - lines_out:
      - L24
      sources_out:
      - S1
      min_fault_a: 378.46
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L47
      sources_out:
      - S1
      min_fault_a: 369.18
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L613
      sources_out:
      - S1
      min_fault_a: 363.1
      floor_a: 305.99
      blind: false
      sGroup: 6
    - lines_out:
      - L15
      sources_out:
      - S8
      min_fault_a: 357.27
      floor_a: 177.47
      blind: false
      sGroup: 6
    - lines_out:
      - L1213
      sources_out:
      - S1
      min_fault_a: 356.51
      floor_a: 294.25
      blind: false
      sGroup: 6
    - lines_out:
      - L612
      sources_out:
      - S1
      min_fault_a: 356.41
      floor_a: 314.9
      blind: false
      sGroup: 6
    - lines_out: []
      sources_out:
      - S1
      min_fault_a: 353.52
      floor_a: 350.84
      blind: true
      sGroup: 5
    - lines_out:
      - L15
      sources_out: []
      min_fault_a: 351.64
      floor_a: 177.51
      blind: false
      sGroup: 7
    - lines_out:
      - L34
      sources_out:
      - S1
      min_fault_a: 349.6
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L15
      sources_out:
      - S2
      min_fault_a: 339.26
      floor_a: 173.76
      blind: false
      sGroup: 7
    - lines_out:
      - L12
      sources_out:
      - S1
      min_fault_a: 336.95
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L15
      sources_out:
      - S1
      min_fault_a: 336.95
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L23
      sources_out:
      - S1
      min_fault_a: 324.58
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L45
      sources_out:
      - S1
      min_fault_a: 316.48
      floor_a: 58.5
      blind: false
      sGroup: 7
    - lines_out:
      - L78
      sources_out:
      - S1
      min_fault_a: 312.41
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L15
      sources_out:
      - S3
      min_fault_a: 307.63
      floor_a: 174.15
      blind: false
      sGroup: 7
    - lines_out:
      - L25
      sources_out:
      - S1
      min_fault_a: 307.22
      floor_a: 50.0
      blind: false
      sGroup: 7
  R611:
    relay: R611
    width_a: 100.0
    groups:
    - sGroup: 1
      lower_a: 903.45
      upper_a: 1003.45
      StrVal: 729.81
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 2
      lower_a: 803.45
      upper_a: 903.45
      StrVal: 403.7
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 3
      lower_a: 703.45
      upper_a: 803.45
      StrVal: 670.1
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 4
      lower_a: 603.45
      upper_a: 703.45
      StrVal: 593.91
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 5
      lower_a: 503.45
      upper_a: 603.45
      StrVal: 443.06
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 6
      lower_a: 203.45
      upper_a: 303.45
      StrVal: 145.66
      TmMult: 0.025
      curve: standard inverse/IEC
    selection:
    - lines_out:
      - L910
      sources_out:
      - S6
      min_fault_a: 1003.45
      floor_a: 442.82
      blind: false
      sGroup: 1
    - lines_out:
      - L1011
      sources_out:
      - S6
      min_fault_a: 943.22
      floor_a: 729.81
      blind: false
      sGroup: 1
    - lines_out:
      - L910
      sources_out: []
      min_fault_a: 827.08
      floor_a: 403.7
      blind: false
      sGroup: 2
    - lines_out:
      - L910
      sources_out:
      - S2
      min_fault_a: 794.21
      floor_a: 416.07
      blind: false
      sGroup: 3
    - lines_out:
      - L910
      sources_out:
      - S3
      min_fault_a: 782.61
      floor_a: 447.08
      blind: false
      sGroup: 3
    - lines_out:
      - L910
      sources_out:
      - S8
      min_fault_a: 779.74
      floor_a: 418.25
      blind: false
      sGroup: 3
    - lines_out:
      - L1011
      sources_out: []
      min_fault_a: 775.82
      floor_a: 659.72
      blind: false
      sGroup: 3
    - lines_out:
      - L1011
      sources_out:
      - S2
      min_fault_a: 752.66
      floor_a: 670.1
      blind: false
      sGroup: 3
    - lines_out:
      - L910
      sources_out:
      - S1
      min_fault_a: 742.09
      floor_a: 350.07
      blind: false
      sGroup: 3
    - lines_out:
      - L1011
      sources_out:
      - S3
      min_fault_a: 740.0
      floor_a: 709.93
      blind: true
      sGroup: 1
    - lines_out:
      - L1011
      sources_out:
      - S8
      min_fault_a: 735.52
      floor_a: 663.01
      blind: false
      sGroup: 3
    - lines_out:
      - L79
      sources_out:
      - S6
      min_fault_a: 721.91
      floor_a: 247.28
      blind: false
      sGroup: 3
    - lines_out:
      - L1011
      sources_out:
      - S1
      min_fault_a: 702.1
      floor_a: 420.23
      blind: false
      sGroup: 4
    - lines_out:
      - L47
      sources_out:
      - S6
      min_fault_a: 697.03
      floor_a: 195.85
      blind: false
      sGroup: 4
    - lines_out:
      - L78
      sources_out:
      - S6
      min_fault_a: 681.02
      floor_a: 133.07
      blind: false
      sGroup: 4
    - lines_out:
      - L45
      sources_out:
      - S6
      min_fault_a: 661.98
      floor_a: 172.17
      blind: false
      sGroup: 4
    - lines_out:
      - L24
      sources_out:
      - S6
      min_fault_a: 643.8
      floor_a: 126.9
      blind: false
      sGroup: 4
    - lines_out:
      - L49
      sources_out:
      - S6
      min_fault_a: 641.63
      floor_a: 214.79
      blind: false
      sGroup: 4
    - lines_out: []
      sources_out:
      - S6
      min_fault_a: 634.62
      floor_a: 441.39
      blind: false
      sGroup: 4
    - lines_out:
      - L34
      sources_out:
      - S6
      min_fault_a: 634.01
      floor_a: 138.25
      blind: false
      sGroup: 4
    - lines_out:
      - L612
      sources_out:
      - S6
      min_fault_a: 631.91
      floor_a: 685.23
      blind: true
      sGroup: 1
    - lines_out:
      - L1213
      sources_out:
      - S6
      min_fault_a: 631.1
      floor_a: 142.98
      blind: false
      sGroup: 4
    - lines_out:
      - L23
      sources_out:
      - S6
      min_fault_a: 630.81
      floor_a: 121.85
      blind: false
      sGroup: 4
    - lines_out:
      - L1314
      sources_out:
      - S1
      min_fault_a: 626.04
      floor_a: 308.26
      blind: false
      sGroup: 4
    - lines_out:
      - L1314
      sources_out:
      - S8
      min_fault_a: 625.48
      floor_a: 355.6
      blind: false
      sGroup: 4
    - lines_out:
      - L613
      sources_out:
      - S6
      min_fault_a: 621.55
      floor_a: 593.91
      blind: false
      sGroup: 4
    - lines_out:
      - L1314
      sources_out:
      - S3
      min_fault_a: 620.75
      floor_a: 352.07
      blind: false
      sGroup: 4
    - lines_out:
      - L25
      sources_out:
      - S6
      min_fault_a: 616.89
      floor_a: 123.31
      blind: false
      sGroup: 4
    - lines_out:
      - L79
      sources_out:
      - S1
      min_fault_a: 614.28
      floor_a: 289.81
      blind: false
      sGroup: 4
    - lines_out:
      - L1314
      sources_out: []
      min_fault_a: 613.71
      floor_a: 306.78
      blind: false
      sGroup: 4
    - lines_out:
      - L1314
      sources_out:
      - S2
      min_fault_a: 609.85
      floor_a: 323.46
      blind: false
      sGroup: 4
    - lines_out:
      - L12
      sources_out:
      - S6
      min_fault_a: 607.81
      floor_a: 114.19
      blind: false
      sGroup: 4
    - lines_out:
      - L49
      sources_out:
      - S1
      min_fault_a: 604.41
      floor_a: 266.42
      blind: false
      sGroup: 4
    - lines_out:
      - L34
      sources_out:
      - S1
      min_fault_a: 603.48
      floor_a: 267.87
      blind: false
      sGroup: 4
    - lines_out:
      - L24
      sources_out:
      - S1
      min_fault_a: 603.38
      floor_a: 264.02
      blind: false
      sGroup: 5
    - lines_out:
      - L1213
      sources_out:
      - S1
      min_fault_a: 600.85
      floor_a: 257.97
      blind: false
      sGroup: 5
    - lines_out:
      - L613
      sources_out:
      - S1
      min_fault_a: 600.26
      floor_a: 298.29
      blind: false
      sGroup: 5
    - lines_out: []
      sources_out:
      - S1
      min_fault_a: 598.98
      floor_a: 388.3
      blind: false
      sGroup: 5
    - lines_out:
      - L47
      sources_out:
      - S1
      min_fault_a: 598.97
      floor_a: 254.24
      blind: false
      sGroup: 5
    - lines_out:
      - L45
      sources_out:
      - S1
      min_fault_a: 597.69
      floor_a: 251.78
      blind: false
      sGroup: 5
    - lines_out:
      - L12
      sources_out:
      - S1
      min_fault_a: 596.72
      floor_a: 250.33
      blind: false
      sGroup: 5
    - lines_out:
      - L15
      sources_out:
      - S1
      min_fault_a: 596.72
      floor_a: 250.33
      blind: false
      sGroup: 5
    - lines_out:
      - L47
      sources_out:
      - S8
      min_fault_a: 595.78
      floor_a: 300.67
      blind: false
      sGroup: 5
    - lines_out:
      - L79
      sources_out:
      - S8
      min_fault_a: 595.59
      floor_a: 300.67
      blind: false
      sGroup: 5
    - lines_out:
      - L23
      sources_out:
      - S1
      min_fault_a: 595.26
      floor_a: 247.78
      blind: false
      sGroup: 5
    - lines_out:
      - L79
      sources_out:
      - S3
      min_fault_a: 594.82
      floor_a: 306.53
      blind: false
      sGroup: 5
    - lines_out:
      - L49
      sources_out:
      - S8
      min_fault_a: 593.08
      floor_a: 294.18
      blind: false
      sGroup: 5
    - lines_out:
      - L34
      sources_out:
      - S8
      min_fault_a: 593.02
      floor_a: 296.5
      blind: false
      sGroup: 5
    - lines_out:
      - L79
      sources_out: []
      min_fault_a: 592.99
      floor_a: 286.33
      blind: false
      sGroup: 5
    - lines_out:
      - L25
      sources_out:
      - S1
      min_fault_a: 592.71
      floor_a: 243.29
      blind: false
      sGroup: 5
    - lines_out:
      - L24
      sources_out:
      - S8
      min_fault_a: 592.58
      floor_a: 294.94
      blind: false
      sGroup: 5
    - lines_out:
      - L613
      sources_out:
      - S8
      min_fault_a: 591.8
      floor_a: 327.99
      blind: false
      sGroup: 5
    - lines_out:
      - L78
      sources_out:
      - S3
      min_fault_a: 591.5
      floor_a: 306.46
      blind: false
      sGroup: 5
    - lines_out:
      - L79
      sources_out:
      - S2
      min_fault_a: 591.5
      floor_a: 293.36
      blind: false
      sGroup: 5
    - lines_out:
      - L49
      sources_out: []
      min_fault_a: 590.65
      floor_a: 263.07
      blind: false
      sGroup: 5
    - lines_out:
      - L45
      sources_out:
      - S8
      min_fault_a: 590.46
      floor_a: 287.11
      blind: false
      sGroup: 5
    - lines_out:
      - L45
      sources_out:
      - S3
      min_fault_a: 589.96
      floor_a: 292.7
      blind: false
      sGroup: 5
    - lines_out:
      - L1213
      sources_out:
      - S8
      min_fault_a: 589.86
      floor_a: 285.2
      blind: false
      sGroup: 5
    - lines_out:
      - L612
      sources_out:
      - S1
      min_fault_a: 589.81
      floor_a: 277.2
      blind: false
      sGroup: 5
    - lines_out:
      - L24
      sources_out: []
      min_fault_a: 589.08
      floor_a: 260.35
      blind: false
      sGroup: 5
    - lines_out:
      - L1213
      sources_out: []
      min_fault_a: 587.97
      floor_a: 255.68
      blind: false
      sGroup: 5
    - lines_out:
      - L24
      sources_out:
      - S3
      min_fault_a: 587.7
      floor_a: 290.55
      blind: false
      sGroup: 5
    - lines_out:
      - L613
      sources_out:
      - S3
      min_fault_a: 587.59
      floor_a: 325.14
      blind: false
      sGroup: 5
    - lines_out:
      - L78
      sources_out: []
      min_fault_a: 587.22
      floor_a: 280.0
      blind: false
      sGroup: 5
    - lines_out:
      - L78
      sources_out:
      - S8
      min_fault_a: 587.22
      floor_a: 280.0
      blind: false
      sGroup: 5
    - lines_out: []
      sources_out:
      - S8
      min_fault_a: 587.22
      floor_a: 414.44
      blind: false
      sGroup: 5
    - lines_out:
      - L12
      sources_out:
      - S8
      min_fault_a: 587.2
      floor_a: 280.35
      blind: false
      sGroup: 5
    - lines_out:
      - L23
      sources_out:
      - S3
      min_fault_a: 586.96
      floor_a: 288.41
      blind: false
      sGroup: 5
    - lines_out:
      - L78
      sources_out:
      - S2
      min_fault_a: 586.71
      floor_a: 289.59
      blind: false
      sGroup: 5
    - lines_out:
      - L12
      sources_out: []
      min_fault_a: 586.41
      floor_a: 246.78
      blind: false
      sGroup: 5
    - lines_out: []
      sources_out: []
      min_fault_a: 586.06
      floor_a: 400.04
      blind: false
      sGroup: 5
    - lines_out:
      - L49
      sources_out:
      - S3
      min_fault_a: 586.01
      floor_a: 284.78
      blind: false
      sGroup: 5
    - lines_out:
      - L56
      sources_out:
      - S1
      min_fault_a: 585.99
      floor_a: 259.67
      blind: false
      sGroup: 5
    - lines_out:
      - L1213
      sources_out:
      - S3
      min_fault_a: 585.64
      floor_a: 282.71
      blind: false
      sGroup: 5
    - lines_out:
      - L47
      sources_out: []
      min_fault_a: 585.37
      floor_a: 250.25
      blind: false
      sGroup: 5
    - lines_out:
      - L23
      sources_out:
      - S8
      min_fault_a: 585.36
      floor_a: 274.95
      blind: false
      sGroup: 5
    - lines_out:
      - L15
      sources_out: []
      min_fault_a: 584.43
      floor_a: 250.49
      blind: false
      sGroup: 5
    - lines_out:
      - L45
      sources_out: []
      min_fault_a: 583.89
      floor_a: 247.23
      blind: false
      sGroup: 5
    - lines_out:
      - L34
      sources_out: []
      min_fault_a: 583.8
      floor_a: 265.7
      blind: false
      sGroup: 5
    - lines_out:
      - L23
      sources_out: []
      min_fault_a: 583.52
      floor_a: 244.96
      blind: false
      sGroup: 5
    - lines_out: []
      sources_out:
      - S3
      min_fault_a: 583.04
      floor_a: 443.06
      blind: false
      sGroup: 5
    - lines_out:
      - L34
      sources_out:
      - S2
      min_fault_a: 582.74
      floor_a: 273.54
      blind: false
      sGroup: 5
    - lines_out:
      - L12
      sources_out:
      - S3
      min_fault_a: 582.52
      floor_a: 286.85
      blind: false
      sGroup: 5
    - lines_out:
      - L34
      sources_out:
      - S3
      min_fault_a: 582.43
      floor_a: 275.88
      blind: false
      sGroup: 5
    - lines_out:
      - L49
      sources_out:
      - S2
      min_fault_a: 582.3
      floor_a: 270.66
      blind: false
      sGroup: 5
    - lines_out:
      - L914
      sources_out:
      - S8
      min_fault_a: 582.01
      floor_a: 267.11
      blind: false
      sGroup: 5
    - lines_out:
      - L914
      sources_out:
      - S1
      min_fault_a: 581.94
      floor_a: 216.99
      blind: false
      sGroup: 5
    - lines_out:
      - L613
      sources_out:
      - S2
      min_fault_a: 581.36
      floor_a: 306.07
      blind: false
      sGroup: 5
    - lines_out:
      - L613
      sources_out: []
      min_fault_a: 580.91
      floor_a: 295.43
      blind: false
      sGroup: 5
    - lines_out:
      - L25
      sources_out:
      - S8
      min_fault_a: 580.7
      floor_a: 268.51
      blind: false
      sGroup: 5
    - lines_out:
      - L1213
      sources_out:
      - S2
      min_fault_a: 580.53
      floor_a: 265.41
      blind: false
      sGroup: 5
    - lines_out:
      - L47
      sources_out:
      - S3
      min_fault_a: 579.85
      floor_a: 269.93
      blind: false
      sGroup: 5
    - lines_out:
      - L25
      sources_out:
      - S3
      min_fault_a: 579.82
      floor_a: 271.97
      blind: false
      sGroup: 5
    - lines_out:
      - L25
      sources_out: []
      min_fault_a: 579.79
      floor_a: 240.91
      blind: false
      sGroup: 5
    - lines_out:
      - L24
      sources_out:
      - S2
      min_fault_a: 579.78
      floor_a: 265.05
      blind: false
      sGroup: 5
    - lines_out:
      - L612
      sources_out:
      - S8
      min_fault_a: 579.69
      floor_a: 303.81
      blind: false
      sGroup: 5
    - lines_out:
      - L45
      sources_out:
      - S2
      min_fault_a: 579.4
      floor_a: 263.45
      blind: false
      sGroup: 5
    - lines_out:
      - L56
      sources_out: []
      min_fault_a: 579.08
      floor_a: 266.42
      blind: false
      sGroup: 5
    - lines_out: []
      sources_out:
      - S2
      min_fault_a: 578.36
      floor_a: 411.99
      blind: false
      sGroup: 5
    - lines_out:
      - L15
      sources_out:
      - S8
      min_fault_a: 578.04
      floor_a: 271.61
      blind: false
      sGroup: 5
    - lines_out:
      - L12
      sources_out:
      - S2
      min_fault_a: 577.92
      floor_a: 268.07
      blind: false
      sGroup: 5
    - lines_out:
      - L914
      sources_out:
      - S3
      min_fault_a: 577.52
      floor_a: 264.13
      blind: false
      sGroup: 5
    - lines_out:
      - L25
      sources_out:
      - S2
      min_fault_a: 576.68
      floor_a: 258.26
      blind: false
      sGroup: 5
    - lines_out:
      - L47
      sources_out:
      - S2
      min_fault_a: 576.62
      floor_a: 256.95
      blind: false
      sGroup: 5
    - lines_out:
      - L612
      sources_out:
      - S3
      min_fault_a: 575.6
      floor_a: 301.21
      blind: false
      sGroup: 5
    - lines_out:
      - L56
      sources_out:
      - S2
      min_fault_a: 575.39
      floor_a: 270.03
      blind: false
      sGroup: 5
    - lines_out:
      - L23
      sources_out:
      - S2
      min_fault_a: 575.14
      floor_a: 252.42
      blind: false
      sGroup: 5
    - lines_out:
      - L56
      sources_out:
      - S8
      min_fault_a: 574.06
      floor_a: 271.35
      blind: false
      sGroup: 5
    - lines_out:
      - L1314
      sources_out:
      - S6
      min_fault_a: 573.86
      floor_a: 177.09
      blind: false
      sGroup: 5
    - lines_out:
      - L612
      sources_out: []
      min_fault_a: 570.44
      floor_a: 274.46
      blind: false
      sGroup: 5
    - lines_out:
      - L612
      sources_out:
      - S2
      min_fault_a: 570.33
      floor_a: 284.02
      blind: false
      sGroup: 5
    - lines_out:
      - L914
      sources_out: []
      min_fault_a: 570.13
      floor_a: 217.44
      blind: false
      sGroup: 5
    - lines_out:
      - L914
      sources_out:
      - S6
      min_fault_a: 569.62
      floor_a: 195.11
      blind: false
      sGroup: 5
    - lines_out:
      - L15
      sources_out:
      - S2
      min_fault_a: 567.15
      floor_a: 250.72
      blind: false
      sGroup: 5
    - lines_out:
      - L15
      sources_out:
      - S3
      min_fault_a: 566.95
      floor_a: 262.84
      blind: false
      sGroup: 5
    - lines_out:
      - L914
      sources_out:
      - S2
      min_fault_a: 566.38
      floor_a: 234.96
      blind: false
      sGroup: 5
    - lines_out:
      - L56
      sources_out:
      - S3
      min_fault_a: 565.64
      floor_a: 273.05
      blind: false
      sGroup: 5
    - lines_out:
      - L78
      sources_out:
      - S1
      min_fault_a: 556.07
      floor_a: 277.06
      blind: false
      sGroup: 5
    - lines_out:
      - L15
      sources_out:
      - S6
      min_fault_a: 510.07
      floor_a: 78.38
      blind: false
      sGroup: 5
    - lines_out:
      - L56
      sources_out:
      - S6
      min_fault_a: 286.62
      floor_a: 145.66
      blind: false
      sGroup: 6
  R612:
    relay: R612
    width_a: 100.0
    groups:
    - sGroup: 1
      lower_a: 910.28
      upper_a: 1010.28
      StrVal: 584.59
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 2
      lower_a: 710.28
      upper_a: 810.28
      StrVal: 554.22
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 3
      lower_a: 610.28
      upper_a: 710.28
      StrVal: 322.16
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 4
      lower_a: 510.28
      upper_a: 610.28
      StrVal: 334.24
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 5
      lower_a: 410.28
      upper_a: 510.28
      StrVal: 269.46
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 6
      lower_a: 817.5
      upper_a: 917.5
      StrVal: 817.5
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 7
      lower_a: 921.76
      upper_a: 1021.76
      StrVal: 921.76
      TmMult: 0.025
      curve: standard inverse/IEC
    selection:
    - lines_out:
      - L1213
      sources_out:
      - S6
      min_fault_a: 1010.28
      floor_a: 584.59
      blind: false
      sGroup: 1
    - lines_out:
      - L1213
      sources_out: []
      min_fault_a: 797.29
      floor_a: 510.24
      blind: false
      sGroup: 2
    - lines_out:
      - L1213
      sources_out:
      - S8
      min_fault_a: 782.81
      floor_a: 520.47
      blind: false
      sGroup: 2
    - lines_out:
      - L1213
      sources_out:
      - S2
      min_fault_a: 769.7
      floor_a: 523.04
      blind: false
      sGroup: 2
    - lines_out:
      - L1213
      sources_out:
      - S3
      min_fault_a: 758.48
      floor_a: 554.22
      blind: false
      sGroup: 2
    - lines_out:
      - L1213
      sources_out:
      - S1
      min_fault_a: 740.42
      floor_a: 288.81
      blind: false
      sGroup: 2
    - lines_out:
      - L914
      sources_out:
      - S6
      min_fault_a: 722.21
      floor_a: 202.05
      blind: false
      sGroup: 2
    - lines_out:
      - L613
      sources_out:
      - S6
      min_fault_a: 700.3
      floor_a: 921.76
      blind: true
      sGroup: 7
    - lines_out:
      - L1314
      sources_out:
      - S6
      min_fault_a: 694.77
      floor_a: 322.16
      blind: false
      sGroup: 3
    - lines_out:
      - L79
      sources_out:
      - S6
      min_fault_a: 660.54
      floor_a: 155.5
      blind: false
      sGroup: 3
    - lines_out:
      - L78
      sources_out:
      - S6
      min_fault_a: 649.08
      floor_a: 127.2
      blind: false
      sGroup: 3
    - lines_out:
      - L47
      sources_out:
      - S6
      min_fault_a: 642.93
      floor_a: 124.96
      blind: false
      sGroup: 3
    - lines_out:
      - L45
      sources_out:
      - S6
      min_fault_a: 635.73
      floor_a: 120.08
      blind: false
      sGroup: 3
    - lines_out:
      - L23
      sources_out:
      - S6
      min_fault_a: 617.0
      floor_a: 116.63
      blind: false
      sGroup: 3
    - lines_out:
      - L910
      sources_out:
      - S6
      min_fault_a: 615.48
      floor_a: 170.16
      blind: false
      sGroup: 3
    - lines_out: []
      sources_out:
      - S6
      min_fault_a: 614.54
      floor_a: 273.75
      blind: false
      sGroup: 3
    - lines_out:
      - L613
      sources_out:
      - S1
      min_fault_a: 609.15
      floor_a: 314.81
      blind: false
      sGroup: 4
    - lines_out:
      - L1011
      sources_out:
      - S6
      min_fault_a: 606.04
      floor_a: 143.55
      blind: false
      sGroup: 4
    - lines_out:
      - L24
      sources_out:
      - S6
      min_fault_a: 604.43
      floor_a: 124.82
      blind: false
      sGroup: 4
    - lines_out:
      - L49
      sources_out:
      - S6
      min_fault_a: 600.39
      floor_a: 142.43
      blind: false
      sGroup: 4
    - lines_out:
      - L914
      sources_out: []
      min_fault_a: 599.4
      floor_a: 194.24
      blind: false
      sGroup: 4
    - lines_out:
      - L613
      sources_out:
      - S8
      min_fault_a: 595.51
      floor_a: 334.24
      blind: false
      sGroup: 4
    - lines_out:
      - L611
      sources_out:
      - S6
      min_fault_a: 593.91
      floor_a: 817.5
      blind: true
      sGroup: 6
    - lines_out:
      - L25
      sources_out:
      - S6
      min_fault_a: 593.11
      floor_a: 110.79
      blind: false
      sGroup: 4
    - lines_out:
      - L613
      sources_out:
      - S3
      min_fault_a: 591.41
      floor_a: 331.63
      blind: false
      sGroup: 4
    - lines_out:
      - L34
      sources_out:
      - S6
      min_fault_a: 590.67
      floor_a: 124.15
      blind: false
      sGroup: 4
    - lines_out:
      - L613
      sources_out: []
      min_fault_a: 589.09
      floor_a: 310.75
      blind: false
      sGroup: 4
    - lines_out:
      - L12
      sources_out:
      - S6
      min_fault_a: 587.87
      floor_a: 119.79
      blind: false
      sGroup: 4
    - lines_out:
      - L613
      sources_out:
      - S2
      min_fault_a: 587.81
      floor_a: 317.9
      blind: false
      sGroup: 4
    - lines_out:
      - L914
      sources_out:
      - S2
      min_fault_a: 577.09
      floor_a: 194.03
      blind: false
      sGroup: 4
    - lines_out:
      - L1314
      sources_out: []
      min_fault_a: 570.77
      floor_a: 247.73
      blind: false
      sGroup: 4
    - lines_out:
      - L914
      sources_out:
      - S3
      min_fault_a: 562.81
      floor_a: 191.47
      blind: false
      sGroup: 4
    - lines_out:
      - L914
      sources_out:
      - S8
      min_fault_a: 558.2
      floor_a: 192.51
      blind: false
      sGroup: 4
    - lines_out:
      - L1314
      sources_out:
      - S2
      min_fault_a: 551.98
      floor_a: 251.32
      blind: false
      sGroup: 4
    - lines_out:
      - L47
      sources_out: []
      min_fault_a: 551.45
      floor_a: 175.32
      blind: false
      sGroup: 4
    - lines_out:
      - L1314
      sources_out:
      - S3
      min_fault_a: 542.78
      floor_a: 270.71
      blind: false
      sGroup: 4
    - lines_out:
      - L47
      sources_out:
      - S8
      min_fault_a: 540.31
      floor_a: 193.18
      blind: false
      sGroup: 4
    - lines_out:
      - L45
      sources_out: []
      min_fault_a: 536.42
      floor_a: 174.19
      blind: false
      sGroup: 4
    - lines_out:
      - L47
      sources_out:
      - S2
      min_fault_a: 534.85
      floor_a: 177.12
      blind: false
      sGroup: 4
    - lines_out:
      - L1314
      sources_out:
      - S8
      min_fault_a: 534.68
      floor_a: 250.89
      blind: false
      sGroup: 4
    - lines_out:
      - L45
      sources_out:
      - S8
      min_fault_a: 534.49
      floor_a: 188.3
      blind: false
      sGroup: 4
    - lines_out:
      - L79
      sources_out: []
      min_fault_a: 528.24
      floor_a: 188.45
      blind: false
      sGroup: 4
    - lines_out:
      - L47
      sources_out:
      - S3
      min_fault_a: 522.52
      floor_a: 181.54
      blind: false
      sGroup: 4
    - lines_out:
      - L78
      sources_out: []
      min_fault_a: 519.52
      floor_a: 185.66
      blind: false
      sGroup: 4
    - lines_out:
      - L78
      sources_out:
      - S8
      min_fault_a: 519.52
      floor_a: 185.66
      blind: false
      sGroup: 4
    - lines_out: []
      sources_out:
      - S8
      min_fault_a: 519.52
      floor_a: 249.62
      blind: false
      sGroup: 4
    - lines_out:
      - L914
      sources_out:
      - S1
      min_fault_a: 516.12
      floor_a: 198.39
      blind: false
      sGroup: 4
    - lines_out: []
      sources_out: []
      min_fault_a: 515.71
      floor_a: 247.14
      blind: false
      sGroup: 4
    - lines_out:
      - L45
      sources_out:
      - S2
      min_fault_a: 515.1
      floor_a: 179.5
      blind: false
      sGroup: 4
    - lines_out:
      - L23
      sources_out:
      - S8
      min_fault_a: 513.67
      floor_a: 183.86
      blind: false
      sGroup: 4
    - lines_out:
      - L79
      sources_out:
      - S8
      min_fault_a: 511.73
      floor_a: 193.18
      blind: false
      sGroup: 4
    - lines_out:
      - L24
      sources_out: []
      min_fault_a: 511.71
      floor_a: 178.93
      blind: false
      sGroup: 4
    - lines_out:
      - L79
      sources_out:
      - S2
      min_fault_a: 510.82
      floor_a: 190.37
      blind: false
      sGroup: 4
    - lines_out:
      - L23
      sources_out: []
      min_fault_a: 510.45
      floor_a: 173.44
      blind: false
      sGroup: 4
    - lines_out:
      - L15
      sources_out:
      - S6
      min_fault_a: 509.73
      floor_a: 105.51
      blind: false
      sGroup: 5
    - lines_out:
      - L45
      sources_out:
      - S3
      min_fault_a: 505.99
      floor_a: 189.92
      blind: false
      sGroup: 5
    - lines_out:
      - L12
      sources_out: []
      min_fault_a: 503.46
      floor_a: 174.42
      blind: false
      sGroup: 5
    - lines_out:
      - L24
      sources_out:
      - S8
      min_fault_a: 501.82
      floor_a: 190.98
      blind: false
      sGroup: 5
    - lines_out:
      - L79
      sources_out:
      - S3
      min_fault_a: 501.48
      floor_a: 194.86
      blind: false
      sGroup: 5
    - lines_out:
      - L49
      sources_out: []
      min_fault_a: 499.29
      floor_a: 179.99
      blind: false
      sGroup: 5
    - lines_out:
      - L12
      sources_out:
      - S8
      min_fault_a: 498.48
      floor_a: 185.76
      blind: false
      sGroup: 5
    - lines_out:
      - L611
      sources_out:
      - S1
      min_fault_a: 497.67
      floor_a: 233.42
      blind: false
      sGroup: 5
    - lines_out: []
      sources_out:
      - S2
      min_fault_a: 496.49
      floor_a: 250.57
      blind: false
      sGroup: 5
    - lines_out:
      - L78
      sources_out:
      - S2
      min_fault_a: 495.52
      floor_a: 188.51
      blind: false
      sGroup: 5
    - lines_out:
      - L1314
      sources_out:
      - S1
      min_fault_a: 495.51
      floor_a: 149.64
      blind: false
      sGroup: 5
    - lines_out:
      - L34
      sources_out: []
      min_fault_a: 495.27
      floor_a: 180.82
      blind: false
      sGroup: 5
    - lines_out:
      - L49
      sources_out:
      - S8
      min_fault_a: 494.63
      floor_a: 190.82
      blind: false
      sGroup: 5
    - lines_out:
      - L24
      sources_out:
      - S2
      min_fault_a: 494.43
      floor_a: 180.04
      blind: false
      sGroup: 5
    - lines_out:
      - L910
      sources_out: []
      min_fault_a: 493.99
      floor_a: 156.07
      blind: false
      sGroup: 5
    - lines_out:
      - L23
      sources_out:
      - S2
      min_fault_a: 493.81
      floor_a: 175.53
      blind: false
      sGroup: 5
    - lines_out:
      - L1011
      sources_out:
      - S1
      min_fault_a: 492.75
      floor_a: 195.36
      blind: false
      sGroup: 5
    - lines_out:
      - L611
      sources_out:
      - S8
      min_fault_a: 490.72
      floor_a: 246.01
      blind: false
      sGroup: 5
    - lines_out:
      - L79
      sources_out:
      - S1
      min_fault_a: 489.2
      floor_a: 191.58
      blind: false
      sGroup: 5
    - lines_out:
      - L611
      sources_out:
      - S3
      min_fault_a: 487.48
      floor_a: 244.1
      blind: false
      sGroup: 5
    - lines_out:
      - L24
      sources_out:
      - S3
      min_fault_a: 486.89
      floor_a: 188.94
      blind: false
      sGroup: 5
    - lines_out:
      - L611
      sources_out: []
      min_fault_a: 486.84
      floor_a: 230.17
      blind: false
      sGroup: 5
    - lines_out:
      - L49
      sources_out:
      - S1
      min_fault_a: 486.06
      floor_a: 183.01
      blind: false
      sGroup: 5
    - lines_out:
      - L24
      sources_out:
      - S1
      min_fault_a: 485.72
      floor_a: 182.13
      blind: false
      sGroup: 5
    - lines_out:
      - L23
      sources_out:
      - S3
      min_fault_a: 485.69
      floor_a: 188.18
      blind: false
      sGroup: 5
    - lines_out:
      - L611
      sources_out:
      - S2
      min_fault_a: 485.36
      floor_a: 234.86
      blind: false
      sGroup: 5
    - lines_out:
      - L34
      sources_out:
      - S1
      min_fault_a: 484.89
      floor_a: 183.32
      blind: false
      sGroup: 5
    - lines_out:
      - L34
      sources_out:
      - S8
      min_fault_a: 484.25
      floor_a: 191.52
      blind: false
      sGroup: 5
    - lines_out:
      - L47
      sources_out:
      - S1
      min_fault_a: 484.25
      floor_a: 178.52
      blind: false
      sGroup: 5
    - lines_out: []
      sources_out:
      - S1
      min_fault_a: 484.25
      floor_a: 222.37
      blind: false
      sGroup: 5
    - lines_out:
      - L25
      sources_out:
      - S8
      min_fault_a: 484.07
      floor_a: 181.24
      blind: false
      sGroup: 5
    - lines_out:
      - L45
      sources_out:
      - S1
      min_fault_a: 483.73
      floor_a: 177.59
      blind: false
      sGroup: 5
    - lines_out:
      - L1011
      sources_out: []
      min_fault_a: 483.47
      floor_a: 193.04
      blind: false
      sGroup: 5
    - lines_out:
      - L12
      sources_out:
      - S1
      min_fault_a: 483.27
      floor_a: 177.01
      blind: false
      sGroup: 5
    - lines_out:
      - L15
      sources_out:
      - S1
      min_fault_a: 483.27
      floor_a: 177.01
      blind: false
      sGroup: 5
    - lines_out:
      - L23
      sources_out:
      - S1
      min_fault_a: 482.58
      floor_a: 176.02
      blind: false
      sGroup: 5
    - lines_out: []
      sources_out:
      - S3
      min_fault_a: 482.03
      floor_a: 269.46
      blind: false
      sGroup: 5
    - lines_out:
      - L25
      sources_out: []
      min_fault_a: 481.74
      floor_a: 171.69
      blind: false
      sGroup: 5
    - lines_out:
      - L49
      sources_out:
      - S2
      min_fault_a: 481.58
      floor_a: 182.12
      blind: false
      sGroup: 5
    - lines_out:
      - L25
      sources_out:
      - S1
      min_fault_a: 481.52
      floor_a: 174.3
      blind: false
      sGroup: 5
    - lines_out:
      - L1011
      sources_out:
      - S8
      min_fault_a: 480.05
      floor_a: 209.24
      blind: false
      sGroup: 5
    - lines_out:
      - L910
      sources_out:
      - S8
      min_fault_a: 478.52
      floor_a: 172.63
      blind: false
      sGroup: 5
    - lines_out:
      - L34
      sources_out:
      - S2
      min_fault_a: 478.47
      floor_a: 183.05
      blind: false
      sGroup: 5
    - lines_out:
      - L34
      sources_out:
      - S3
      min_fault_a: 477.31
      floor_a: 183.72
      blind: false
      sGroup: 5
    - lines_out:
      - L1011
      sources_out:
      - S3
      min_fault_a: 476.83
      floor_a: 207.55
      blind: false
      sGroup: 5
    - lines_out:
      - L1011
      sources_out:
      - S2
      min_fault_a: 474.7
      floor_a: 198.08
      blind: false
      sGroup: 5
    - lines_out:
      - L56
      sources_out:
      - S1
      min_fault_a: 474.39
      floor_a: 180.6
      blind: false
      sGroup: 5
    - lines_out:
      - L12
      sources_out:
      - S2
      min_fault_a: 474.09
      floor_a: 180.69
      blind: false
      sGroup: 5
    - lines_out:
      - L910
      sources_out:
      - S1
      min_fault_a: 473.37
      floor_a: 157.65
      blind: false
      sGroup: 5
    - lines_out:
      - L78
      sources_out:
      - S3
      min_fault_a: 472.87
      floor_a: 194.33
      blind: false
      sGroup: 5
    - lines_out:
      - L49
      sources_out:
      - S3
      min_fault_a: 472.22
      floor_a: 186.95
      blind: false
      sGroup: 5
    - lines_out:
      - L25
      sources_out:
      - S2
      min_fault_a: 470.64
      floor_a: 177.54
      blind: false
      sGroup: 5
    - lines_out:
      - L910
      sources_out:
      - S2
      min_fault_a: 468.12
      floor_a: 161.47
      blind: false
      sGroup: 5
    - lines_out:
      - L56
      sources_out: []
      min_fault_a: 466.58
      floor_a: 181.56
      blind: false
      sGroup: 5
    - lines_out:
      - L15
      sources_out: []
      min_fault_a: 466.38
      floor_a: 175.28
      blind: false
      sGroup: 5
    - lines_out:
      - L25
      sources_out:
      - S3
      min_fault_a: 463.86
      floor_a: 182.16
      blind: false
      sGroup: 5
    - lines_out:
      - L56
      sources_out:
      - S2
      min_fault_a: 462.46
      floor_a: 182.1
      blind: false
      sGroup: 5
    - lines_out:
      - L12
      sources_out:
      - S3
      min_fault_a: 462.03
      floor_a: 187.07
      blind: false
      sGroup: 5
    - lines_out:
      - L910
      sources_out:
      - S3
      min_fault_a: 462.02
      floor_a: 171.17
      blind: false
      sGroup: 5
    - lines_out:
      - L15
      sources_out:
      - S8
      min_fault_a: 461.86
      floor_a: 181.8
      blind: false
      sGroup: 5
    - lines_out:
      - L56
      sources_out:
      - S8
      min_fault_a: 460.96
      floor_a: 182.3
      blind: false
      sGroup: 5
    - lines_out:
      - L56
      sources_out:
      - S3
      min_fault_a: 459.05
      floor_a: 182.56
      blind: false
      sGroup: 5
    - lines_out:
      - L15
      sources_out:
      - S2
      min_fault_a: 457.44
      floor_a: 173.87
      blind: false
      sGroup: 5
    - lines_out:
      - L15
      sources_out:
      - S3
      min_fault_a: 454.38
      floor_a: 177.54
      blind: false
      sGroup: 5
    - lines_out:
      - L78
      sources_out:
      - S1
      min_fault_a: 447.57
      floor_a: 181.35
      blind: false
      sGroup: 5
    - lines_out:
      - L56
      sources_out:
      - S6
      min_fault_a: 431.34
      floor_a: 213.17
      blind: false
      sGroup: 5
  R613:
    relay: R613
    width_a: 70.0
    groups:
    - sGroup: 1
      lower_a: 657.85
      upper_a: 727.85
      StrVal: 531.87
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 2
      lower_a: 587.85
      upper_a: 657.85
      StrVal: 412.08
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 3
      lower_a: 517.85
      upper_a: 587.85
      StrVal: 484.35
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 4
      lower_a: 447.85
      upper_a: 517.85
      StrVal: 327.93
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 5
      lower_a: 377.85
      upper_a: 447.85
      StrVal: 188.93
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 6
      lower_a: 307.85
      upper_a: 377.85
      StrVal: 153.93
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 7
      lower_a: 167.85
      upper_a: 237.85
      StrVal: 150.13
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 8
      lower_a: 740.68
      upper_a: 810.68
      StrVal: 740.68
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 9
      lower_a: 932.33
      upper_a: 1002.33
      StrVal: 932.33
      TmMult: 0.025
      curve: standard inverse/IEC
    selection:
    - lines_out:
      - L914
      sources_out:
      - S6
      min_fault_a: 727.85
      floor_a: 325.92
      blind: false
      sGroup: 1
    - lines_out:
      - L1314
      sources_out:
      - S6
      min_fault_a: 694.77
      floor_a: 531.87
      blind: false
      sGroup: 1
    - lines_out:
      - L612
      sources_out:
      - S6
      min_fault_a: 635.49
      floor_a: 932.33
      blind: true
      sGroup: 9
    - lines_out:
      - L1213
      sources_out:
      - S6
      min_fault_a: 628.86
      floor_a: 412.08
      blind: false
      sGroup: 2
    - lines_out:
      - L612
      sources_out:
      - S1
      min_fault_a: 624.37
      floor_a: 348.8
      blind: false
      sGroup: 2
    - lines_out:
      - L612
      sources_out:
      - S8
      min_fault_a: 613.29
      floor_a: 373.18
      blind: false
      sGroup: 2
    - lines_out:
      - L612
      sources_out:
      - S3
      min_fault_a: 609.03
      floor_a: 370.21
      blind: false
      sGroup: 2
    - lines_out:
      - L612
      sources_out: []
      min_fault_a: 604.37
      floor_a: 344.54
      blind: false
      sGroup: 2
    - lines_out:
      - L612
      sources_out:
      - S2
      min_fault_a: 603.97
      floor_a: 353.46
      blind: false
      sGroup: 2
    - lines_out:
      - L914
      sources_out: []
      min_fault_a: 599.36
      floor_a: 298.58
      blind: false
      sGroup: 2
    - lines_out:
      - L1213
      sources_out:
      - S1
      min_fault_a: 588.7
      floor_a: 231.0
      blind: false
      sGroup: 2
    - lines_out:
      - L1213
      sources_out:
      - S8
      min_fault_a: 577.93
      floor_a: 367.18
      blind: false
      sGroup: 3
    - lines_out:
      - L1213
      sources_out: []
      min_fault_a: 576.04
      floor_a: 358.9
      blind: false
      sGroup: 3
    - lines_out:
      - L914
      sources_out:
      - S2
      min_fault_a: 575.91
      floor_a: 307.33
      blind: false
      sGroup: 3
    - lines_out:
      - L1213
      sources_out:
      - S3
      min_fault_a: 573.77
      floor_a: 388.36
      blind: false
      sGroup: 3
    - lines_out:
      - L1314
      sources_out: []
      min_fault_a: 570.77
      floor_a: 478.16
      blind: false
      sGroup: 3
    - lines_out:
      - L1213
      sources_out:
      - S2
      min_fault_a: 568.59
      floor_a: 371.73
      blind: false
      sGroup: 3
    - lines_out:
      - L914
      sources_out:
      - S3
      min_fault_a: 561.97
      floor_a: 329.79
      blind: false
      sGroup: 3
    - lines_out:
      - L914
      sources_out:
      - S8
      min_fault_a: 556.25
      floor_a: 308.87
      blind: false
      sGroup: 3
    - lines_out:
      - L1314
      sources_out:
      - S2
      min_fault_a: 551.98
      floor_a: 484.35
      blind: false
      sGroup: 3
    - lines_out:
      - L1314
      sources_out:
      - S3
      min_fault_a: 542.78
      floor_a: 518.89
      blind: true
      sGroup: 1
    - lines_out:
      - L79
      sources_out:
      - S6
      min_fault_a: 540.04
      floor_a: 186.69
      blind: false
      sGroup: 3
    - lines_out:
      - L1314
      sources_out:
      - S8
      min_fault_a: 534.68
      floor_a: 479.93
      blind: false
      sGroup: 3
    - lines_out:
      - L611
      sources_out:
      - S8
      min_fault_a: 527.23
      floor_a: 346.57
      blind: false
      sGroup: 3
    - lines_out:
      - L611
      sources_out:
      - S1
      min_fault_a: 525.1
      floor_a: 316.8
      blind: false
      sGroup: 3
    - lines_out:
      - L611
      sources_out:
      - S3
      min_fault_a: 523.56
      floor_a: 343.54
      blind: false
      sGroup: 3
    - lines_out:
      - L47
      sources_out:
      - S6
      min_fault_a: 521.81
      floor_a: 148.4
      blind: false
      sGroup: 3
    - lines_out:
      - L611
      sources_out:
      - S2
      min_fault_a: 516.35
      floor_a: 324.21
      blind: false
      sGroup: 4
    - lines_out:
      - L611
      sources_out: []
      min_fault_a: 514.69
      floor_a: 313.51
      blind: false
      sGroup: 4
    - lines_out:
      - L914
      sources_out:
      - S1
      min_fault_a: 514.26
      floor_a: 247.76
      blind: false
      sGroup: 4
    - lines_out:
      - L1011
      sources_out:
      - S8
      min_fault_a: 503.01
      floor_a: 273.5
      blind: false
      sGroup: 4
    - lines_out:
      - L78
      sources_out:
      - S6
      min_fault_a: 500.76
      floor_a: 115.62
      blind: false
      sGroup: 4
    - lines_out:
      - L1011
      sources_out:
      - S1
      min_fault_a: 499.97
      floor_a: 241.29
      blind: false
      sGroup: 4
    - lines_out:
      - L1314
      sources_out:
      - S1
      min_fault_a: 495.51
      floor_a: 301.45
      blind: false
      sGroup: 4
    - lines_out:
      - L79
      sources_out:
      - S1
      min_fault_a: 494.67
      floor_a: 234.46
      blind: false
      sGroup: 4
    - lines_out:
      - L1011
      sources_out:
      - S3
      min_fault_a: 493.72
      floor_a: 270.92
      blind: false
      sGroup: 4
    - lines_out:
      - L1011
      sources_out:
      - S2
      min_fault_a: 492.13
      floor_a: 251.12
      blind: false
      sGroup: 4
    - lines_out:
      - L1011
      sources_out: []
      min_fault_a: 490.33
      floor_a: 239.72
      blind: false
      sGroup: 4
    - lines_out:
      - L45
      sources_out:
      - S6
      min_fault_a: 488.98
      floor_a: 137.49
      blind: false
      sGroup: 4
    - lines_out:
      - L49
      sources_out:
      - S1
      min_fault_a: 487.08
      floor_a: 216.93
      blind: false
      sGroup: 4
    - lines_out:
      - L34
      sources_out:
      - S1
      min_fault_a: 486.35
      floor_a: 217.98
      blind: false
      sGroup: 4
    - lines_out:
      - L24
      sources_out:
      - S1
      min_fault_a: 486.29
      floor_a: 215.14
      blind: false
      sGroup: 4
    - lines_out:
      - L79
      sources_out: []
      min_fault_a: 483.62
      floor_a: 231.48
      blind: false
      sGroup: 4
    - lines_out: []
      sources_out:
      - S1
      min_fault_a: 482.98
      floor_a: 294.03
      blind: false
      sGroup: 4
    - lines_out:
      - L47
      sources_out:
      - S1
      min_fault_a: 482.97
      floor_a: 207.8
      blind: false
      sGroup: 4
    - lines_out:
      - L45
      sources_out:
      - S1
      min_fault_a: 482.02
      floor_a: 205.95
      blind: false
      sGroup: 4
    - lines_out:
      - L45
      sources_out:
      - S8
      min_fault_a: 481.51
      floor_a: 231.97
      blind: false
      sGroup: 4
    - lines_out:
      - L12
      sources_out:
      - S1
      min_fault_a: 481.3
      floor_a: 204.86
      blind: false
      sGroup: 4
    - lines_out:
      - L15
      sources_out:
      - S1
      min_fault_a: 481.3
      floor_a: 204.86
      blind: false
      sGroup: 4
    - lines_out:
      - L56
      sources_out:
      - S1
      min_fault_a: 480.89
      floor_a: 211.89
      blind: false
      sGroup: 4
    - lines_out:
      - L23
      sources_out:
      - S1
      min_fault_a: 480.16
      floor_a: 202.93
      blind: false
      sGroup: 4
    - lines_out:
      - L47
      sources_out:
      - S8
      min_fault_a: 479.73
      floor_a: 242.11
      blind: false
      sGroup: 4
    - lines_out:
      - L79
      sources_out:
      - S8
      min_fault_a: 479.72
      floor_a: 242.11
      blind: false
      sGroup: 4
    - lines_out:
      - L79
      sources_out:
      - S3
      min_fault_a: 479.09
      floor_a: 246.4
      blind: false
      sGroup: 4
    - lines_out:
      - L78
      sources_out: []
      min_fault_a: 479.06
      floor_a: 226.64
      blind: false
      sGroup: 4
    - lines_out:
      - L78
      sources_out:
      - S8
      min_fault_a: 479.06
      floor_a: 226.64
      blind: false
      sGroup: 4
    - lines_out: []
      sources_out:
      - S8
      min_fault_a: 479.06
      floor_a: 306.86
      blind: false
      sGroup: 4
    - lines_out:
      - L12
      sources_out:
      - S8
      min_fault_a: 479.04
      floor_a: 226.89
      blind: false
      sGroup: 4
    - lines_out:
      - L25
      sources_out:
      - S1
      min_fault_a: 478.31
      floor_a: 199.55
      blind: false
      sGroup: 4
    - lines_out:
      - L24
      sources_out:
      - S6
      min_fault_a: 478.27
      floor_a: 110.06
      blind: false
      sGroup: 4
    - lines_out:
      - L49
      sources_out:
      - S8
      min_fault_a: 477.71
      floor_a: 237.25
      blind: false
      sGroup: 4
    - lines_out:
      - L23
      sources_out:
      - S8
      min_fault_a: 477.67
      floor_a: 222.86
      blind: false
      sGroup: 4
    - lines_out:
      - L34
      sources_out:
      - S8
      min_fault_a: 477.64
      floor_a: 238.96
      blind: false
      sGroup: 4
    - lines_out:
      - L24
      sources_out:
      - S8
      min_fault_a: 477.32
      floor_a: 237.79
      blind: false
      sGroup: 4
    - lines_out:
      - L79
      sources_out:
      - S2
      min_fault_a: 476.64
      floor_a: 236.61
      blind: false
      sGroup: 4
    - lines_out:
      - L34
      sources_out: []
      min_fault_a: 476.58
      floor_a: 216.0
      blind: false
      sGroup: 4
    - lines_out:
      - L49
      sources_out: []
      min_fault_a: 476.44
      floor_a: 214.06
      blind: false
      sGroup: 4
    - lines_out:
      - L78
      sources_out:
      - S3
      min_fault_a: 476.42
      floor_a: 246.25
      blind: false
      sGroup: 4
    - lines_out:
      - L49
      sources_out:
      - S6
      min_fault_a: 476.34
      floor_a: 163.62
      blind: false
      sGroup: 4
    - lines_out:
      - L45
      sources_out:
      - S3
      min_fault_a: 475.33
      floor_a: 236.07
      blind: false
      sGroup: 4
    - lines_out:
      - L24
      sources_out: []
      min_fault_a: 475.23
      floor_a: 212.01
      blind: false
      sGroup: 4
    - lines_out:
      - L34
      sources_out:
      - S6
      min_fault_a: 474.64
      floor_a: 108.69
      blind: false
      sGroup: 4
    - lines_out:
      - L24
      sources_out:
      - S3
      min_fault_a: 473.6
      floor_a: 234.42
      blind: false
      sGroup: 4
    - lines_out:
      - L12
      sources_out: []
      min_fault_a: 473.29
      floor_a: 201.94
      blind: false
      sGroup: 4
    - lines_out:
      - L45
      sources_out:
      - S2
      min_fault_a: 473.19
      floor_a: 214.21
      blind: false
      sGroup: 4
    - lines_out:
      - L23
      sources_out:
      - S3
      min_fault_a: 473.04
      floor_a: 232.82
      blind: false
      sGroup: 4
    - lines_out: []
      sources_out: []
      min_fault_a: 472.97
      floor_a: 296.78
      blind: false
      sGroup: 4
    - lines_out:
      - L78
      sources_out:
      - S2
      min_fault_a: 472.85
      floor_a: 233.68
      blind: false
      sGroup: 4
    - lines_out:
      - L47
      sources_out: []
      min_fault_a: 472.46
      floor_a: 204.46
      blind: false
      sGroup: 4
    - lines_out: []
      sources_out:
      - S2
      min_fault_a: 472.4
      floor_a: 305.25
      blind: false
      sGroup: 4
    - lines_out:
      - L49
      sources_out:
      - S3
      min_fault_a: 472.36
      floor_a: 230.12
      blind: false
      sGroup: 4
    - lines_out:
      - L15
      sources_out: []
      min_fault_a: 471.8
      floor_a: 204.61
      blind: false
      sGroup: 4
    - lines_out:
      - L45
      sources_out: []
      min_fault_a: 471.34
      floor_a: 202.19
      blind: false
      sGroup: 4
    - lines_out:
      - L25
      sources_out:
      - S2
      min_fault_a: 471.17
      floor_a: 210.32
      blind: false
      sGroup: 4
    - lines_out:
      - L47
      sources_out:
      - S2
      min_fault_a: 471.1
      floor_a: 209.35
      blind: false
      sGroup: 4
    - lines_out:
      - L23
      sources_out: []
      min_fault_a: 471.06
      floor_a: 200.51
      blind: false
      sGroup: 4
    - lines_out: []
      sources_out:
      - S3
      min_fault_a: 470.11
      floor_a: 327.93
      blind: false
      sGroup: 4
    - lines_out:
      - L23
      sources_out:
      - S2
      min_fault_a: 470.0
      floor_a: 205.97
      blind: false
      sGroup: 4
    - lines_out:
      - L34
      sources_out:
      - S2
      min_fault_a: 469.91
      floor_a: 221.75
      blind: false
      sGroup: 4
    - lines_out:
      - L56
      sources_out: []
      min_fault_a: 469.79
      floor_a: 216.64
      blind: false
      sGroup: 4
    - lines_out:
      - L12
      sources_out:
      - S3
      min_fault_a: 469.66
      floor_a: 231.55
      blind: false
      sGroup: 4
    - lines_out:
      - L34
      sources_out:
      - S3
      min_fault_a: 469.65
      floor_a: 223.46
      blind: false
      sGroup: 4
    - lines_out:
      - L49
      sources_out:
      - S2
      min_fault_a: 469.6
      floor_a: 219.62
      blind: false
      sGroup: 4
    - lines_out: []
      sources_out:
      - S6
      min_fault_a: 469.08
      floor_a: 325.22
      blind: false
      sGroup: 4
    - lines_out:
      - L25
      sources_out:
      - S8
      min_fault_a: 468.42
      floor_a: 217.98
      blind: false
      sGroup: 4
    - lines_out:
      - L25
      sources_out: []
      min_fault_a: 468.29
      floor_a: 197.42
      blind: false
      sGroup: 4
    - lines_out:
      - L25
      sources_out:
      - S3
      min_fault_a: 467.72
      floor_a: 220.5
      blind: false
      sGroup: 4
    - lines_out:
      - L47
      sources_out:
      - S3
      min_fault_a: 467.71
      floor_a: 219.0
      blind: false
      sGroup: 4
    - lines_out:
      - L24
      sources_out:
      - S2
      min_fault_a: 467.69
      floor_a: 215.41
      blind: false
      sGroup: 4
    - lines_out:
      - L56
      sources_out:
      - S2
      min_fault_a: 466.89
      floor_a: 219.18
      blind: false
      sGroup: 4
    - lines_out:
      - L15
      sources_out:
      - S8
      min_fault_a: 466.37
      floor_a: 220.19
      blind: false
      sGroup: 4
    - lines_out:
      - L12
      sources_out:
      - S2
      min_fault_a: 466.24
      floor_a: 217.57
      blind: false
      sGroup: 4
    - lines_out:
      - L56
      sources_out:
      - S8
      min_fault_a: 465.85
      floor_a: 220.12
      blind: false
      sGroup: 4
    - lines_out:
      - L23
      sources_out:
      - S6
      min_fault_a: 464.55
      floor_a: 96.92
      blind: false
      sGroup: 4
    - lines_out:
      - L56
      sources_out:
      - S3
      min_fault_a: 464.52
      floor_a: 221.31
      blind: false
      sGroup: 4
    - lines_out:
      - L910
      sources_out:
      - S1
      min_fault_a: 462.13
      floor_a: 166.21
      blind: false
      sGroup: 4
    - lines_out:
      - L910
      sources_out:
      - S8
      min_fault_a: 460.17
      floor_a: 200.71
      blind: false
      sGroup: 4
    - lines_out:
      - L15
      sources_out:
      - S2
      min_fault_a: 458.15
      floor_a: 204.48
      blind: false
      sGroup: 4
    - lines_out:
      - L15
      sources_out:
      - S3
      min_fault_a: 457.93
      floor_a: 213.41
      blind: false
      sGroup: 4
    - lines_out:
      - L25
      sources_out:
      - S6
      min_fault_a: 457.59
      floor_a: 97.56
      blind: false
      sGroup: 4
    - lines_out:
      - L910
      sources_out:
      - S3
      min_fault_a: 456.86
      floor_a: 198.56
      blind: false
      sGroup: 4
    - lines_out:
      - L78
      sources_out:
      - S1
      min_fault_a: 454.86
      floor_a: 223.77
      blind: false
      sGroup: 4
    - lines_out:
      - L910
      sources_out: []
      min_fault_a: 452.93
      floor_a: 166.22
      blind: false
      sGroup: 4
    - lines_out:
      - L910
      sources_out:
      - S2
      min_fault_a: 449.28
      floor_a: 178.31
      blind: false
      sGroup: 4
    - lines_out:
      - L12
      sources_out:
      - S6
      min_fault_a: 447.91
      floor_a: 100.53
      blind: false
      sGroup: 4
    - lines_out:
      - L611
      sources_out:
      - S6
      min_fault_a: 418.17
      floor_a: 740.68
      blind: true
      sGroup: 8
    - lines_out:
      - L1011
      sources_out:
      - S6
      min_fault_a: 413.4
      floor_a: 142.19
      blind: false
      sGroup: 5
    - lines_out:
      - L910
      sources_out:
      - S6
      min_fault_a: 410.42
      floor_a: 145.66
      blind: false
      sGroup: 5
    - lines_out:
      - L15
      sources_out:
      - S6
      min_fault_a: 370.16
      floor_a: 74.31
      blind: false
      sGroup: 6
    - lines_out:
      - L56
      sources_out:
      - S6
      min_fault_a: 193.36
      floor_a: 150.13
      blind: false
      sGroup: 7
  R65:
    relay: R65
    width_a: 40.0
    groups:
    - sGroup: 1
      lower_a: 372.76
      upper_a: 412.76
      StrVal: 277.6
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 2
      lower_a: 332.76
      upper_a: 372.76
      StrVal: 225.3
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 3
      lower_a: 292.76
      upper_a: 332.76
      StrVal: 146.38
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 4
      lower_a: 212.76
      upper_a: 252.76
      StrVal: 106.38
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 5
      lower_a: 172.76
      upper_a: 212.76
      StrVal: 148.58
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 6
      lower_a: 132.76
      upper_a: 172.76
      StrVal: 66.38
      TmMult: 0.025
      curve: standard inverse/IEC
    selection:
    - lines_out:
      - L45
      sources_out:
      - S1
      min_fault_a: 412.76
      floor_a: 236.25
      blind: false
      sGroup: 1
    - lines_out:
      - L45
      sources_out: []
      min_fault_a: 411.26
      floor_a: 50.0
      blind: false
      sGroup: 1
    - lines_out:
      - L25
      sources_out:
      - S1
      min_fault_a: 392.43
      floor_a: 265.02
      blind: false
      sGroup: 1
    - lines_out:
      - L25
      sources_out: []
      min_fault_a: 389.39
      floor_a: 57.13
      blind: false
      sGroup: 1
    - lines_out:
      - L23
      sources_out:
      - S1
      min_fault_a: 386.99
      floor_a: 191.11
      blind: false
      sGroup: 1
    - lines_out:
      - L12
      sources_out:
      - S1
      min_fault_a: 384.93
      floor_a: 224.19
      blind: false
      sGroup: 1
    - lines_out:
      - L15
      sources_out:
      - S1
      min_fault_a: 384.93
      floor_a: 264.85
      blind: false
      sGroup: 1
    - lines_out:
      - L23
      sources_out: []
      min_fault_a: 384.84
      floor_a: 50.0
      blind: false
      sGroup: 1
    - lines_out:
      - L45
      sources_out:
      - S2
      min_fault_a: 384.25
      floor_a: 50.0
      blind: false
      sGroup: 1
    - lines_out:
      - L1314
      sources_out:
      - S1
      min_fault_a: 383.95
      floor_a: 50.0
      blind: false
      sGroup: 1
    - lines_out:
      - L12
      sources_out: []
      min_fault_a: 383.31
      floor_a: 137.2
      blind: false
      sGroup: 1
    - lines_out:
      - L611
      sources_out:
      - S1
      min_fault_a: 383.18
      floor_a: 97.92
      blind: false
      sGroup: 1
    - lines_out:
      - L1011
      sources_out:
      - S1
      min_fault_a: 382.02
      floor_a: 50.0
      blind: false
      sGroup: 1
    - lines_out:
      - L49
      sources_out:
      - S1
      min_fault_a: 381.73
      floor_a: 50.0
      blind: false
      sGroup: 1
    - lines_out:
      - L1314
      sources_out: []
      min_fault_a: 381.53
      floor_a: 64.86
      blind: false
      sGroup: 1
    - lines_out:
      - L47
      sources_out:
      - S1
      min_fault_a: 381.13
      floor_a: 79.74
      blind: false
      sGroup: 1
    - lines_out:
      - L611
      sources_out: []
      min_fault_a: 380.94
      floor_a: 118.61
      blind: false
      sGroup: 1
    - lines_out: []
      sources_out:
      - S1
      min_fault_a: 380.54
      floor_a: 277.6
      blind: false
      sGroup: 1
    - lines_out:
      - L47
      sources_out: []
      min_fault_a: 379.74
      floor_a: 50.0
      blind: false
      sGroup: 1
    - lines_out:
      - L1011
      sources_out: []
      min_fault_a: 379.52
      floor_a: 59.23
      blind: false
      sGroup: 1
    - lines_out:
      - L49
      sources_out: []
      min_fault_a: 378.9
      floor_a: 50.0
      blind: false
      sGroup: 1
    - lines_out:
      - L1213
      sources_out:
      - S1
      min_fault_a: 377.59
      floor_a: 50.0
      blind: false
      sGroup: 1
    - lines_out:
      - L15
      sources_out: []
      min_fault_a: 375.44
      floor_a: 244.76
      blind: false
      sGroup: 1
    - lines_out:
      - L1213
      sources_out: []
      min_fault_a: 374.7
      floor_a: 50.0
      blind: false
      sGroup: 1
    - lines_out: []
      sources_out: []
      min_fault_a: 374.07
      floor_a: 193.33
      blind: false
      sGroup: 1
    - lines_out:
      - L914
      sources_out:
      - S1
      min_fault_a: 371.76
      floor_a: 50.0
      blind: false
      sGroup: 2
    - lines_out:
      - L613
      sources_out:
      - S1
      min_fault_a: 371.3
      floor_a: 50.0
      blind: false
      sGroup: 2
    - lines_out:
      - L1314
      sources_out:
      - S2
      min_fault_a: 369.86
      floor_a: 56.59
      blind: false
      sGroup: 2
    - lines_out:
      - L914
      sources_out: []
      min_fault_a: 369.33
      floor_a: 50.0
      blind: false
      sGroup: 2
    - lines_out:
      - L611
      sources_out:
      - S2
      min_fault_a: 369.13
      floor_a: 109.09
      blind: false
      sGroup: 2
    - lines_out:
      - L15
      sources_out:
      - S2
      min_fault_a: 369.07
      floor_a: 225.3
      blind: false
      sGroup: 2
    - lines_out:
      - L23
      sources_out:
      - S2
      min_fault_a: 368.19
      floor_a: 50.0
      blind: false
      sGroup: 2
    - lines_out:
      - L612
      sources_out:
      - S1
      min_fault_a: 367.72
      floor_a: 50.0
      blind: false
      sGroup: 2
    - lines_out:
      - L1011
      sources_out:
      - S2
      min_fault_a: 367.33
      floor_a: 50.2
      blind: false
      sGroup: 2
    - lines_out:
      - L25
      sources_out:
      - S2
      min_fault_a: 367.19
      floor_a: 65.14
      blind: false
      sGroup: 2
    - lines_out:
      - L24
      sources_out:
      - S1
      min_fault_a: 366.82
      floor_a: 183.52
      blind: false
      sGroup: 2
    - lines_out:
      - L910
      sources_out:
      - S1
      min_fault_a: 366.57
      floor_a: 50.0
      blind: false
      sGroup: 2
    - lines_out:
      - L49
      sources_out:
      - S2
      min_fault_a: 366.12
      floor_a: 50.0
      blind: false
      sGroup: 2
    - lines_out:
      - L613
      sources_out: []
      min_fault_a: 364.96
      floor_a: 58.85
      blind: false
      sGroup: 2
    - lines_out:
      - L612
      sources_out: []
      min_fault_a: 364.77
      floor_a: 50.0
      blind: false
      sGroup: 2
    - lines_out:
      - L24
      sources_out: []
      min_fault_a: 364.74
      floor_a: 50.0
      blind: false
      sGroup: 2
    - lines_out:
      - L910
      sources_out: []
      min_fault_a: 364.16
      floor_a: 50.0
      blind: false
      sGroup: 2
    - lines_out:
      - L47
      sources_out:
      - S2
      min_fault_a: 363.72
      floor_a: 50.0
      blind: false
      sGroup: 2
    - lines_out:
      - L45
      sources_out:
      - S8
      min_fault_a: 361.55
      floor_a: 50.0
      blind: false
      sGroup: 2
    - lines_out:
      - L34
      sources_out:
      - S1
      min_fault_a: 361.43
      floor_a: 158.43
      blind: false
      sGroup: 2
    - lines_out:
      - L1213
      sources_out:
      - S2
      min_fault_a: 360.19
      floor_a: 50.0
      blind: false
      sGroup: 2
    - lines_out: []
      sources_out:
      - S2
      min_fault_a: 359.32
      floor_a: 190.41
      blind: false
      sGroup: 2
    - lines_out:
      - L34
      sources_out: []
      min_fault_a: 358.52
      floor_a: 50.0
      blind: false
      sGroup: 2
    - lines_out:
      - L914
      sources_out:
      - S2
      min_fault_a: 357.34
      floor_a: 50.0
      blind: false
      sGroup: 2
    - lines_out:
      - L1314
      sources_out:
      - S3
      min_fault_a: 356.52
      floor_a: 50.0
      blind: false
      sGroup: 2
    - lines_out:
      - L25
      sources_out:
      - S8
      min_fault_a: 356.39
      floor_a: 50.0
      blind: false
      sGroup: 2
    - lines_out:
      - L24
      sources_out:
      - S2
      min_fault_a: 355.59
      floor_a: 50.0
      blind: false
      sGroup: 2
    - lines_out:
      - L611
      sources_out:
      - S3
      min_fault_a: 355.1
      floor_a: 84.3
      blind: false
      sGroup: 2
    - lines_out:
      - L1314
      sources_out:
      - S8
      min_fault_a: 354.69
      floor_a: 50.0
      blind: false
      sGroup: 2
    - lines_out:
      - L1011
      sources_out:
      - S3
      min_fault_a: 353.4
      floor_a: 50.0
      blind: false
      sGroup: 2
    - lines_out:
      - L611
      sources_out:
      - S8
      min_fault_a: 353.17
      floor_a: 75.76
      blind: false
      sGroup: 2
    - lines_out:
      - L15
      sources_out:
      - S3
      min_fault_a: 352.9
      floor_a: 208.31
      blind: false
      sGroup: 2
    - lines_out:
      - L910
      sources_out:
      - S2
      min_fault_a: 351.63
      floor_a: 50.0
      blind: false
      sGroup: 2
    - lines_out:
      - L1011
      sources_out:
      - S8
      min_fault_a: 351.53
      floor_a: 50.0
      blind: false
      sGroup: 2
    - lines_out:
      - L12
      sources_out:
      - S2
      min_fault_a: 351.43
      floor_a: 154.53
      blind: false
      sGroup: 2
    - lines_out:
      - L613
      sources_out:
      - S2
      min_fault_a: 351.34
      floor_a: 50.0
      blind: false
      sGroup: 2
    - lines_out:
      - L45
      sources_out:
      - S3
      min_fault_a: 351.08
      floor_a: 50.0
      blind: false
      sGroup: 2
    - lines_out:
      - L47
      sources_out:
      - S3
      min_fault_a: 350.68
      floor_a: 50.0
      blind: false
      sGroup: 2
    - lines_out:
      - L612
      sources_out:
      - S2
      min_fault_a: 350.47
      floor_a: 50.0
      blind: false
      sGroup: 2
    - lines_out:
      - L23
      sources_out:
      - S8
      min_fault_a: 349.41
      floor_a: 50.0
      blind: false
      sGroup: 2
    - lines_out:
      - L25
      sources_out:
      - S3
      min_fault_a: 348.99
      floor_a: 50.0
      blind: false
      sGroup: 2
    - lines_out:
      - L15
      sources_out:
      - S8
      min_fault_a: 348.45
      floor_a: 199.39
      blind: false
      sGroup: 2
    - lines_out:
      - L49
      sources_out:
      - S3
      min_fault_a: 347.82
      floor_a: 50.0
      blind: false
      sGroup: 2
    - lines_out:
      - L34
      sources_out:
      - S2
      min_fault_a: 345.29
      floor_a: 50.0
      blind: false
      sGroup: 2
    - lines_out:
      - L914
      sources_out:
      - S3
      min_fault_a: 344.13
      floor_a: 50.0
      blind: false
      sGroup: 2
    - lines_out:
      - L1213
      sources_out:
      - S3
      min_fault_a: 343.77
      floor_a: 50.0
      blind: false
      sGroup: 2
    - lines_out:
      - L34
      sources_out:
      - S3
      min_fault_a: 343.64
      floor_a: 50.0
      blind: false
      sGroup: 2
    - lines_out: []
      sources_out:
      - S3
      min_fault_a: 342.69
      floor_a: 145.16
      blind: false
      sGroup: 2
    - lines_out:
      - L914
      sources_out:
      - S8
      min_fault_a: 342.31
      floor_a: 50.0
      blind: false
      sGroup: 2
    - lines_out:
      - L1213
      sources_out:
      - S8
      min_fault_a: 341.72
      floor_a: 50.0
      blind: false
      sGroup: 2
    - lines_out:
      - L78
      sources_out: []
      min_fault_a: 340.62
      floor_a: 50.0
      blind: false
      sGroup: 2
    - lines_out:
      - L78
      sources_out:
      - S8
      min_fault_a: 340.62
      floor_a: 50.0
      blind: false
      sGroup: 2
    - lines_out: []
      sources_out:
      - S8
      min_fault_a: 340.62
      floor_a: 151.49
      blind: false
      sGroup: 2
    - lines_out:
      - L12
      sources_out:
      - S8
      min_fault_a: 340.22
      floor_a: 85.98
      blind: false
      sGroup: 2
    - lines_out:
      - L79
      sources_out:
      - S1
      min_fault_a: 340.21
      floor_a: 50.0
      blind: false
      sGroup: 2
    - lines_out:
      - L49
      sources_out:
      - S8
      min_fault_a: 338.38
      floor_a: 50.0
      blind: false
      sGroup: 2
    - lines_out:
      - L79
      sources_out: []
      min_fault_a: 338.26
      floor_a: 50.0
      blind: false
      sGroup: 2
    - lines_out:
      - L910
      sources_out:
      - S3
      min_fault_a: 337.89
      floor_a: 50.0
      blind: false
      sGroup: 2
    - lines_out:
      - L910
      sources_out:
      - S8
      min_fault_a: 335.99
      floor_a: 50.0
      blind: false
      sGroup: 2
    - lines_out:
      - L613
      sources_out:
      - S3
      min_fault_a: 335.24
      floor_a: 50.0
      blind: false
      sGroup: 2
    - lines_out:
      - L612
      sources_out:
      - S3
      min_fault_a: 333.92
      floor_a: 50.0
      blind: false
      sGroup: 2
    - lines_out:
      - L613
      sources_out:
      - S8
      min_fault_a: 333.22
      floor_a: 50.0
      blind: false
      sGroup: 2
    - lines_out:
      - L78
      sources_out:
      - S1
      min_fault_a: 333.1
      floor_a: 50.0
      blind: false
      sGroup: 2
    - lines_out:
      - L612
      sources_out:
      - S8
      min_fault_a: 331.87
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out:
      - L23
      sources_out:
      - S3
      min_fault_a: 331.48
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out:
      - L12
      sources_out:
      - S3
      min_fault_a: 328.86
      floor_a: 73.07
      blind: false
      sGroup: 3
    - lines_out:
      - L24
      sources_out:
      - S3
      min_fault_a: 328.69
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out:
      - L79
      sources_out:
      - S2
      min_fault_a: 325.76
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out:
      - L78
      sources_out:
      - S2
      min_fault_a: 325.59
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out:
      - L24
      sources_out:
      - S8
      min_fault_a: 324.56
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out:
      - L34
      sources_out:
      - S8
      min_fault_a: 322.36
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out:
      - L47
      sources_out:
      - S8
      min_fault_a: 319.76
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out:
      - L79
      sources_out:
      - S8
      min_fault_a: 319.29
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out:
      - L45
      sources_out:
      - S6
      min_fault_a: 318.56
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out:
      - L79
      sources_out:
      - S3
      min_fault_a: 312.54
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out:
      - L78
      sources_out:
      - S3
      min_fault_a: 308.53
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out:
      - L25
      sources_out:
      - S6
      min_fault_a: 246.62
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L47
      sources_out:
      - S6
      min_fault_a: 215.46
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L15
      sources_out:
      - S6
      min_fault_a: 210.69
      floor_a: 148.58
      blind: false
      sGroup: 5
    - lines_out:
      - L23
      sources_out:
      - S6
      min_fault_a: 193.21
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out: []
      sources_out:
      - S6
      min_fault_a: 190.08
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L1213
      sources_out:
      - S6
      min_fault_a: 188.4
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L612
      sources_out:
      - S6
      min_fault_a: 184.38
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L613
      sources_out:
      - S6
      min_fault_a: 179.07
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L49
      sources_out:
      - S6
      min_fault_a: 176.21
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L12
      sources_out:
      - S6
      min_fault_a: 175.91
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L24
      sources_out:
      - S6
      min_fault_a: 172.62
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L1011
      sources_out:
      - S6
      min_fault_a: 159.81
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L910
      sources_out:
      - S6
      min_fault_a: 156.36
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L34
      sources_out:
      - S6
      min_fault_a: 155.22
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L1314
      sources_out:
      - S6
      min_fault_a: 152.88
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L914
      sources_out:
      - S6
      min_fault_a: 151.47
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L78
      sources_out:
      - S6
      min_fault_a: 150.54
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L611
      sources_out:
      - S6
      min_fault_a: 150.1
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L79
      sources_out:
      - S6
      min_fault_a: 142.97
      floor_a: 50.0
      blind: false
      sGroup: 6
  R74:
    relay: R74
    width_a: 50.0
    groups:
    - sGroup: 1
      lower_a: 481.1
      upper_a: 531.1
      StrVal: 370.29
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 2
      lower_a: 381.1
      upper_a: 431.1
      StrVal: 300.31
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 3
      lower_a: 331.1
      upper_a: 381.1
      StrVal: 165.55
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 4
      lower_a: 281.1
      upper_a: 331.1
      StrVal: 180.91
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 5
      lower_a: 231.1
      upper_a: 281.1
      StrVal: 115.55
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 6
      lower_a: 181.1
      upper_a: 231.1
      StrVal: 90.55
      TmMult: 0.025
      curve: standard inverse/IEC
    selection:
    - lines_out:
      - L79
      sources_out:
      - S1
      min_fault_a: 531.1
      floor_a: 370.29
      blind: false
      sGroup: 1
    - lines_out:
      - L79
      sources_out: []
      min_fault_a: 524.94
      floor_a: 242.37
      blind: false
      sGroup: 1
    - lines_out:
      - L79
      sources_out:
      - S2
      min_fault_a: 522.15
      floor_a: 244.96
      blind: false
      sGroup: 1
    - lines_out:
      - L79
      sources_out:
      - S3
      min_fault_a: 519.94
      floor_a: 247.07
      blind: false
      sGroup: 1
    - lines_out:
      - L79
      sources_out:
      - S6
      min_fault_a: 519.13
      floor_a: 247.84
      blind: false
      sGroup: 1
    - lines_out:
      - L45
      sources_out:
      - S3
      min_fault_a: 428.1
      floor_a: 71.96
      blind: false
      sGroup: 2
    - lines_out:
      - L24
      sources_out:
      - S3
      min_fault_a: 426.78
      floor_a: 104.11
      blind: false
      sGroup: 2
    - lines_out:
      - L49
      sources_out:
      - S3
      min_fault_a: 425.85
      floor_a: 50.0
      blind: false
      sGroup: 2
    - lines_out:
      - L23
      sources_out:
      - S3
      min_fault_a: 425.58
      floor_a: 67.85
      blind: false
      sGroup: 2
    - lines_out:
      - L12
      sources_out:
      - S3
      min_fault_a: 424.36
      floor_a: 228.68
      blind: false
      sGroup: 2
    - lines_out: []
      sources_out:
      - S3
      min_fault_a: 419.65
      floor_a: 300.31
      blind: false
      sGroup: 2
    - lines_out:
      - L1213
      sources_out:
      - S3
      min_fault_a: 418.76
      floor_a: 51.24
      blind: false
      sGroup: 2
    - lines_out:
      - L34
      sources_out:
      - S3
      min_fault_a: 418.74
      floor_a: 63.62
      blind: false
      sGroup: 2
    - lines_out:
      - L34
      sources_out:
      - S2
      min_fault_a: 417.59
      floor_a: 50.0
      blind: false
      sGroup: 2
    - lines_out:
      - L56
      sources_out:
      - S3
      min_fault_a: 417.08
      floor_a: 50.0
      blind: false
      sGroup: 2
    - lines_out:
      - L25
      sources_out:
      - S3
      min_fault_a: 416.47
      floor_a: 50.0
      blind: false
      sGroup: 2
    - lines_out:
      - L34
      sources_out:
      - S1
      min_fault_a: 416.13
      floor_a: 213.18
      blind: false
      sGroup: 2
    - lines_out:
      - L910
      sources_out:
      - S3
      min_fault_a: 416.12
      floor_a: 65.03
      blind: false
      sGroup: 2
    - lines_out:
      - L56
      sources_out:
      - S2
      min_fault_a: 415.85
      floor_a: 50.0
      blind: false
      sGroup: 2
    - lines_out:
      - L612
      sources_out:
      - S3
      min_fault_a: 415.82
      floor_a: 50.0
      blind: false
      sGroup: 2
    - lines_out:
      - L56
      sources_out: []
      min_fault_a: 414.4
      floor_a: 50.0
      blind: false
      sGroup: 2
    - lines_out:
      - L12
      sources_out:
      - S2
      min_fault_a: 414.28
      floor_a: 200.53
      blind: false
      sGroup: 2
    - lines_out:
      - L24
      sources_out:
      - S1
      min_fault_a: 414.17
      floor_a: 201.36
      blind: false
      sGroup: 2
    - lines_out:
      - L910
      sources_out:
      - S1
      min_fault_a: 413.87
      floor_a: 78.36
      blind: false
      sGroup: 2
    - lines_out:
      - L34
      sources_out: []
      min_fault_a: 413.69
      floor_a: 50.0
      blind: false
      sGroup: 2
    - lines_out:
      - L24
      sources_out:
      - S2
      min_fault_a: 412.95
      floor_a: 109.65
      blind: false
      sGroup: 2
    - lines_out:
      - L914
      sources_out:
      - S3
      min_fault_a: 412.43
      floor_a: 57.6
      blind: false
      sGroup: 2
    - lines_out:
      - L45
      sources_out:
      - S2
      min_fault_a: 412.1
      floor_a: 61.12
      blind: false
      sGroup: 2
    - lines_out:
      - L56
      sources_out:
      - S1
      min_fault_a: 411.78
      floor_a: 50.0
      blind: false
      sGroup: 2
    - lines_out:
      - L613
      sources_out:
      - S3
      min_fault_a: 411.66
      floor_a: 50.0
      blind: false
      sGroup: 2
    - lines_out:
      - L910
      sources_out: []
      min_fault_a: 410.83
      floor_a: 50.0
      blind: false
      sGroup: 2
    - lines_out:
      - L24
      sources_out: []
      min_fault_a: 410.77
      floor_a: 96.6
      blind: false
      sGroup: 2
    - lines_out: []
      sources_out:
      - S2
      min_fault_a: 410.77
      floor_a: 285.48
      blind: false
      sGroup: 2
    - lines_out:
      - L914
      sources_out:
      - S1
      min_fault_a: 410.73
      floor_a: 73.7
      blind: false
      sGroup: 2
    - lines_out:
      - L49
      sources_out:
      - S2
      min_fault_a: 410.69
      floor_a: 50.0
      blind: false
      sGroup: 2
    - lines_out:
      - L15
      sources_out:
      - S3
      min_fault_a: 410.58
      floor_a: 158.45
      blind: false
      sGroup: 2
    - lines_out:
      - L1213
      sources_out:
      - S2
      min_fault_a: 410.02
      floor_a: 50.0
      blind: false
      sGroup: 2
    - lines_out:
      - L25
      sources_out:
      - S2
      min_fault_a: 409.15
      floor_a: 55.41
      blind: false
      sGroup: 2
    - lines_out:
      - L910
      sources_out:
      - S2
      min_fault_a: 409.11
      floor_a: 50.0
      blind: false
      sGroup: 2
    - lines_out:
      - L1011
      sources_out:
      - S3
      min_fault_a: 408.74
      floor_a: 50.0
      blind: false
      sGroup: 2
    - lines_out: []
      sources_out:
      - S1
      min_fault_a: 408.72
      floor_a: 277.33
      blind: false
      sGroup: 2
    - lines_out:
      - L49
      sources_out:
      - S1
      min_fault_a: 408.58
      floor_a: 137.76
      blind: false
      sGroup: 2
    - lines_out:
      - L1213
      sources_out:
      - S1
      min_fault_a: 408.07
      floor_a: 70.23
      blind: false
      sGroup: 2
    - lines_out:
      - L914
      sources_out: []
      min_fault_a: 407.73
      floor_a: 50.0
      blind: false
      sGroup: 2
    - lines_out:
      - L45
      sources_out:
      - S1
      min_fault_a: 407.36
      floor_a: 199.88
      blind: false
      sGroup: 2
    - lines_out:
      - L612
      sources_out:
      - S2
      min_fault_a: 407.06
      floor_a: 50.0
      blind: false
      sGroup: 2
    - lines_out:
      - L12
      sources_out:
      - S1
      min_fault_a: 406.49
      floor_a: 161.17
      blind: false
      sGroup: 2
    - lines_out:
      - L15
      sources_out:
      - S1
      min_fault_a: 406.49
      floor_a: 154.86
      blind: false
      sGroup: 2
    - lines_out:
      - L1314
      sources_out:
      - S3
      min_fault_a: 406.42
      floor_a: 50.0
      blind: false
      sGroup: 2
    - lines_out: []
      sources_out: []
      min_fault_a: 406.13
      floor_a: 277.47
      blind: false
      sGroup: 2
    - lines_out:
      - L23
      sources_out:
      - S2
      min_fault_a: 406.01
      floor_a: 50.84
      blind: false
      sGroup: 2
    - lines_out:
      - L914
      sources_out:
      - S2
      min_fault_a: 405.77
      floor_a: 50.0
      blind: false
      sGroup: 2
    - lines_out:
      - L1213
      sources_out: []
      min_fault_a: 405.47
      floor_a: 50.0
      blind: false
      sGroup: 2
    - lines_out:
      - L15
      sources_out: []
      min_fault_a: 405.26
      floor_a: 148.46
      blind: false
      sGroup: 2
    - lines_out:
      - L612
      sources_out:
      - S1
      min_fault_a: 405.06
      floor_a: 83.61
      blind: false
      sGroup: 2
    - lines_out:
      - L23
      sources_out:
      - S1
      min_fault_a: 405.04
      floor_a: 160.34
      blind: false
      sGroup: 2
    - lines_out:
      - L15
      sources_out:
      - S2
      min_fault_a: 404.36
      floor_a: 152.88
      blind: false
      sGroup: 2
    - lines_out:
      - L12
      sources_out: []
      min_fault_a: 403.56
      floor_a: 194.82
      blind: false
      sGroup: 2
    - lines_out:
      - L45
      sources_out: []
      min_fault_a: 403.56
      floor_a: 63.84
      blind: false
      sGroup: 2
    - lines_out:
      - L613
      sources_out:
      - S2
      min_fault_a: 403.21
      floor_a: 50.0
      blind: false
      sGroup: 2
    - lines_out:
      - L25
      sources_out:
      - S1
      min_fault_a: 402.5
      floor_a: 171.49
      blind: false
      sGroup: 2
    - lines_out:
      - L612
      sources_out: []
      min_fault_a: 402.47
      floor_a: 50.0
      blind: false
      sGroup: 2
    - lines_out:
      - L23
      sources_out: []
      min_fault_a: 402.33
      floor_a: 50.0
      blind: false
      sGroup: 2
    - lines_out:
      - L49
      sources_out: []
      min_fault_a: 401.81
      floor_a: 50.0
      blind: false
      sGroup: 2
    - lines_out:
      - L1011
      sources_out:
      - S2
      min_fault_a: 401.6
      floor_a: 50.0
      blind: false
      sGroup: 2
    - lines_out:
      - L613
      sources_out:
      - S1
      min_fault_a: 401.36
      floor_a: 78.14
      blind: false
      sGroup: 2
    - lines_out:
      - L1011
      sources_out:
      - S1
      min_fault_a: 400.73
      floor_a: 50.0
      blind: false
      sGroup: 2
    - lines_out:
      - L25
      sources_out: []
      min_fault_a: 399.9
      floor_a: 50.0
      blind: false
      sGroup: 2
    - lines_out:
      - L1314
      sources_out:
      - S2
      min_fault_a: 399.63
      floor_a: 50.0
      blind: false
      sGroup: 2
    - lines_out:
      - L1314
      sources_out:
      - S1
      min_fault_a: 399.01
      floor_a: 50.0
      blind: false
      sGroup: 2
    - lines_out:
      - L613
      sources_out: []
      min_fault_a: 398.81
      floor_a: 50.0
      blind: false
      sGroup: 2
    - lines_out:
      - L1011
      sources_out: []
      min_fault_a: 398.03
      floor_a: 50.0
      blind: false
      sGroup: 2
    - lines_out:
      - L1314
      sources_out: []
      min_fault_a: 396.29
      floor_a: 50.0
      blind: false
      sGroup: 2
    - lines_out:
      - L611
      sources_out:
      - S3
      min_fault_a: 392.98
      floor_a: 50.0
      blind: false
      sGroup: 2
    - lines_out:
      - L79
      sources_out:
      - S8
      min_fault_a: 385.86
      floor_a: 183.06
      blind: false
      sGroup: 2
    - lines_out:
      - L611
      sources_out:
      - S2
      min_fault_a: 385.67
      floor_a: 50.0
      blind: false
      sGroup: 2
    - lines_out:
      - L611
      sources_out:
      - S1
      min_fault_a: 384.37
      floor_a: 50.0
      blind: false
      sGroup: 2
    - lines_out:
      - L611
      sources_out: []
      min_fault_a: 381.91
      floor_a: 50.0
      blind: false
      sGroup: 2
    - lines_out:
      - L49
      sources_out:
      - S8
      min_fault_a: 374.19
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out:
      - L910
      sources_out:
      - S6
      min_fault_a: 334.91
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out:
      - L914
      sources_out:
      - S6
      min_fault_a: 334.76
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out:
      - L1314
      sources_out:
      - S6
      min_fault_a: 328.86
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L1011
      sources_out:
      - S6
      min_fault_a: 327.66
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L24
      sources_out:
      - S6
      min_fault_a: 327.38
      floor_a: 98.46
      blind: false
      sGroup: 4
    - lines_out:
      - L34
      sources_out:
      - S6
      min_fault_a: 326.37
      floor_a: 80.29
      blind: false
      sGroup: 4
    - lines_out:
      - L78
      sources_out:
      - S3
      min_fault_a: 325.7
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L1213
      sources_out:
      - S6
      min_fault_a: 322.45
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L34
      sources_out:
      - S8
      min_fault_a: 322.07
      floor_a: 52.67
      blind: false
      sGroup: 4
    - lines_out: []
      sources_out:
      - S6
      min_fault_a: 321.96
      floor_a: 158.67
      blind: false
      sGroup: 4
    - lines_out:
      - L24
      sources_out:
      - S8
      min_fault_a: 321.3
      floor_a: 75.13
      blind: false
      sGroup: 4
    - lines_out:
      - L23
      sources_out:
      - S6
      min_fault_a: 320.21
      floor_a: 53.46
      blind: false
      sGroup: 4
    - lines_out:
      - L12
      sources_out:
      - S6
      min_fault_a: 320.09
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L45
      sources_out:
      - S6
      min_fault_a: 320.04
      floor_a: 54.09
      blind: false
      sGroup: 4
    - lines_out:
      - L45
      sources_out:
      - S8
      min_fault_a: 317.49
      floor_a: 50.48
      blind: false
      sGroup: 4
    - lines_out:
      - L78
      sources_out:
      - S2
      min_fault_a: 317.41
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L612
      sources_out:
      - S6
      min_fault_a: 314.08
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L910
      sources_out:
      - S8
      min_fault_a: 314.03
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L12
      sources_out:
      - S8
      min_fault_a: 313.74
      floor_a: 152.09
      blind: false
      sGroup: 4
    - lines_out:
      - L78
      sources_out: []
      min_fault_a: 313.61
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L78
      sources_out:
      - S8
      min_fault_a: 313.61
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out: []
      sources_out:
      - S8
      min_fault_a: 313.61
      floor_a: 180.91
      blind: false
      sGroup: 4
    - lines_out:
      - L613
      sources_out:
      - S6
      min_fault_a: 313.18
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L1213
      sources_out:
      - S8
      min_fault_a: 312.69
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L23
      sources_out:
      - S8
      min_fault_a: 311.01
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L914
      sources_out:
      - S8
      min_fault_a: 310.29
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L612
      sources_out:
      - S8
      min_fault_a: 309.7
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L56
      sources_out:
      - S8
      min_fault_a: 308.62
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L15
      sources_out:
      - S8
      min_fault_a: 307.57
      floor_a: 66.18
      blind: false
      sGroup: 4
    - lines_out:
      - L25
      sources_out:
      - S8
      min_fault_a: 307.06
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L611
      sources_out:
      - S6
      min_fault_a: 306.51
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L25
      sources_out:
      - S6
      min_fault_a: 306.21
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L78
      sources_out:
      - S1
      min_fault_a: 305.64
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L613
      sources_out:
      - S8
      min_fault_a: 305.43
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L1011
      sources_out:
      - S8
      min_fault_a: 302.31
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L15
      sources_out:
      - S6
      min_fault_a: 299.9
      floor_a: 51.45
      blind: false
      sGroup: 4
    - lines_out:
      - L1314
      sources_out:
      - S8
      min_fault_a: 299.89
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L611
      sources_out:
      - S8
      min_fault_a: 286.32
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L49
      sources_out:
      - S6
      min_fault_a: 273.22
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L56
      sources_out:
      - S6
      min_fault_a: 231.92
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L78
      sources_out:
      - S6
      min_fault_a: 225.99
      floor_a: 50.0
      blind: false
      sGroup: 6
  R78:
    relay: R78
    width_a: 60.0
    groups:
    - sGroup: 1
      lower_a: 578.3
      upper_a: 638.3
      StrVal: 289.15
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 2
      lower_a: 158.3
      upper_a: 218.3
      StrVal: 111.85
      TmMult: 0.025
      curve: standard inverse/IEC
    selection:
    - lines_out:
      - L1011
      sources_out:
      - S8
      min_fault_a: 638.3
      floor_a: 50.0
      blind: false
      sGroup: 1
    - lines_out:
      - L12
      sources_out:
      - S8
      min_fault_a: 638.3
      floor_a: 50.0
      blind: false
      sGroup: 1
    - lines_out:
      - L1213
      sources_out:
      - S8
      min_fault_a: 638.3
      floor_a: 50.0
      blind: false
      sGroup: 1
    - lines_out:
      - L1314
      sources_out:
      - S8
      min_fault_a: 638.3
      floor_a: 50.0
      blind: false
      sGroup: 1
    - lines_out:
      - L15
      sources_out:
      - S8
      min_fault_a: 638.3
      floor_a: 50.0
      blind: false
      sGroup: 1
    - lines_out:
      - L23
      sources_out:
      - S8
      min_fault_a: 638.3
      floor_a: 50.0
      blind: false
      sGroup: 1
    - lines_out:
      - L24
      sources_out:
      - S8
      min_fault_a: 638.3
      floor_a: 50.0
      blind: false
      sGroup: 1
    - lines_out:
      - L25
      sources_out:
      - S8
      min_fault_a: 638.3
      floor_a: 50.0
      blind: false
      sGroup: 1
    - lines_out:
      - L34
      sources_out:
      - S8
      min_fault_a: 638.3
      floor_a: 50.0
      blind: false
      sGroup: 1
    - lines_out:
      - L45
      sources_out:
      - S8
      min_fault_a: 638.3
      floor_a: 50.0
      blind: false
      sGroup: 1
    - lines_out:
      - L47
      sources_out:
      - S8
      min_fault_a: 638.3
      floor_a: 50.0
      blind: false
      sGroup: 1
    - lines_out:
      - L49
      sources_out:
      - S8
      min_fault_a: 638.3
      floor_a: 50.0
      blind: false
      sGroup: 1
    - lines_out:
      - L56
      sources_out:
      - S8
      min_fault_a: 638.3
      floor_a: 50.0
      blind: false
      sGroup: 1
    - lines_out:
      - L611
      sources_out:
      - S8
      min_fault_a: 638.3
      floor_a: 50.0
      blind: false
      sGroup: 1
    - lines_out:
      - L612
      sources_out:
      - S8
      min_fault_a: 638.3
      floor_a: 50.0
      blind: false
      sGroup: 1
    - lines_out:
      - L613
      sources_out:
      - S8
      min_fault_a: 638.3
      floor_a: 50.0
      blind: false
      sGroup: 1
    - lines_out:
      - L79
      sources_out:
      - S8
      min_fault_a: 638.3
      floor_a: 50.0
      blind: false
      sGroup: 1
    - lines_out:
      - L910
      sources_out:
      - S8
      min_fault_a: 638.3
      floor_a: 50.0
      blind: false
      sGroup: 1
    - lines_out:
      - L914
      sources_out:
      - S8
      min_fault_a: 638.3
      floor_a: 50.0
      blind: false
      sGroup: 1
    - lines_out: []
      sources_out:
      - S8
      min_fault_a: 638.3
      floor_a: 50.0
      blind: false
      sGroup: 1
    - lines_out:
      - L1011
      sources_out: []
      min_fault_a: 212.3
      floor_a: 111.85
      blind: false
      sGroup: 2
    - lines_out:
      - L1011
      sources_out:
      - S1
      min_fault_a: 212.3
      floor_a: 111.85
      blind: false
      sGroup: 2
    - lines_out:
      - L1011
      sources_out:
      - S2
      min_fault_a: 212.3
      floor_a: 111.85
      blind: false
      sGroup: 2
    - lines_out:
      - L1011
      sources_out:
      - S3
      min_fault_a: 212.3
      floor_a: 111.85
      blind: false
      sGroup: 2
    - lines_out:
      - L1011
      sources_out:
      - S6
      min_fault_a: 212.3
      floor_a: 111.85
      blind: false
      sGroup: 2
    - lines_out:
      - L12
      sources_out: []
      min_fault_a: 212.3
      floor_a: 111.85
      blind: false
      sGroup: 2
    - lines_out:
      - L12
      sources_out:
      - S1
      min_fault_a: 212.3
      floor_a: 111.85
      blind: false
      sGroup: 2
    - lines_out:
      - L12
      sources_out:
      - S2
      min_fault_a: 212.3
      floor_a: 111.85
      blind: false
      sGroup: 2
    - lines_out:
      - L12
      sources_out:
      - S3
      min_fault_a: 212.3
      floor_a: 111.85
      blind: false
      sGroup: 2
    - lines_out:
      - L12
      sources_out:
      - S6
      min_fault_a: 212.3
      floor_a: 111.85
      blind: false
      sGroup: 2
    - lines_out:
      - L1213
      sources_out: []
      min_fault_a: 212.3
      floor_a: 111.85
      blind: false
      sGroup: 2
    - lines_out:
      - L1213
      sources_out:
      - S1
      min_fault_a: 212.3
      floor_a: 111.85
      blind: false
      sGroup: 2
    - lines_out:
      - L1213
      sources_out:
      - S2
      min_fault_a: 212.3
      floor_a: 111.85
      blind: false
      sGroup: 2
    - lines_out:
      - L1213
      sources_out:
      - S3
      min_fault_a: 212.3
      floor_a: 111.85
      blind: false
      sGroup: 2
    - lines_out:
      - L1213
      sources_out:
      - S6
      min_fault_a: 212.3
      floor_a: 111.85
      blind: false
      sGroup: 2
    - lines_out:
      - L1314
      sources_out: []
      min_fault_a: 212.3
      floor_a: 111.85
      blind: false
      sGroup: 2
    - lines_out:
      - L1314
      sources_out:
      - S1
      min_fault_a: 212.3
      floor_a: 111.85
      blind: false
      sGroup: 2
    - lines_out:
      - L1314
      sources_out:
      - S2
      min_fault_a: 212.3
      floor_a: 111.85
      blind: false
      sGroup: 2
    - lines_out:
      - L1314
      sources_out:
      - S3
      min_fault_a: 212.3
      floor_a: 111.85
      blind: false
      sGroup: 2
    - lines_out:
      - L1314
      sources_out:
      - S6
      min_fault_a: 212.3
      floor_a: 111.85
      blind: false
      sGroup: 2
    - lines_out:
      - L15
      sources_out: []
      min_fault_a: 212.3
      floor_a: 111.85
      blind: false
      sGroup: 2
    - lines_out:
      - L15
      sources_out:
      - S1
      min_fault_a: 212.3
      floor_a: 111.85
      blind: false
      sGroup: 2
    - lines_out:
      - L15
      sources_out:
      - S2
      min_fault_a: 212.3
      floor_a: 111.85
      blind: false
      sGroup: 2
    - lines_out:
      - L15
      sources_out:
      - S3
      min_fault_a: 212.3
      floor_a: 111.85
      blind: false
      sGroup: 2
    - lines_out:
      - L15
      sources_out:
      - S6
      min_fault_a: 212.3
      floor_a: 111.85
      blind: false
      sGroup: 2
    - lines_out:
      - L23
      sources_out: []
      min_fault_a: 212.3
      floor_a: 111.85
      blind: false
      sGroup: 2
    - lines_out:
      - L23
      sources_out:
      - S1
      min_fault_a: 212.3
      floor_a: 111.85
      blind: false
      sGroup: 2
    - lines_out:
      - L23
      sources_out:
      - S2
      min_fault_a: 212.3
      floor_a: 111.85
      blind: false
      sGroup: 2
    - lines_out:
      - L23
      sources_out:
      - S3
      min_fault_a: 212.3
      floor_a: 111.85
      blind: false
      sGroup: 2
    - lines_out:
      - L23
      sources_out:
      - S6
      min_fault_a: 212.3
      floor_a: 111.85
      blind: false
      sGroup: 2
    - lines_out:
      - L24
      sources_out: []
      min_fault_a: 212.3
      floor_a: 111.85
      blind: false
      sGroup: 2
    - lines_out:
      - L24
      sources_out:
      - S1
      min_fault_a: 212.3
      floor_a: 111.85
      blind: false
      sGroup: 2
    - lines_out:
      - L24
      sources_out:
      - S2
      min_fault_a: 212.3
      floor_a: 111.85
      blind: false
      sGroup: 2
    - lines_out:
      - L24
      sources_out:
      - S3
      min_fault_a: 212.3
      floor_a: 111.85
      blind: false
      sGroup: 2
    - lines_out:
      - L24
      sources_out:
      - S6
      min_fault_a: 212.3
      floor_a: 111.85
      blind: false
      sGroup: 2
    - lines_out:
      - L25
      sources_out: []
      min_fault_a: 212.3
      floor_a: 111.85
      blind: false
      sGroup: 2
    - lines_out:
      - L25
      sources_out:
      - S1
      min_fault_a: 212.3
      floor_a: 111.85
      blind: false
      sGroup: 2
    - lines_out:
      - L25
      sources_out:
      - S2
      min_fault_a: 212.3
      floor_a: 111.85
      blind: false
      sGroup: 2
    - lines_out:
      - L25
      sources_out:
      - S3
      min_fault_a: 212.3
      floor_a: 111.85
      blind: false
      sGroup: 2
    - lines_out:
      - L25
      sources_out:
      - S6
      min_fault_a: 212.3
      floor_a: 111.85
      blind: false
      sGroup: 2
    - lines_out:
      - L34
      sources_out: []
      min_fault_a: 212.3
      floor_a: 111.85
      blind: false
      sGroup: 2
    - lines_out:
      - L34
      sources_out:
      - S1
      min_fault_a: 212.3
      floor_a: 111.85
      blind: false
      sGroup: 2
    - lines_out:
      - L34
      sources_out:
      - S2
      min_fault_a: 212.3
      floor_a: 111.85
      blind: false
      sGroup: 2
    - lines_out:
      - L34
      sources_out:
      - S3
      min_fault_a: 212.3
      floor_a: 111.85
      blind: false
      sGroup: 2
    - lines_out:
      - L34
      sources_out:
      - S6
      min_fault_a: 212.3
      floor_a: 111.85
      blind: false
      sGroup: 2
    - lines_out:
      - L45
      sources_out: []
      min_fault_a: 212.3
      floor_a: 111.85
      blind: false
      sGroup: 2
    - lines_out:
      - L45
      sources_out:
      - S1
      min_fault_a: 212.3
      floor_a: 111.85
      blind: false
      sGroup: 2
    - lines_out:
      - L45
      sources_out:
      - S2
      min_fault_a: 212.3
      floor_a: 111.85
      blind: false
      sGroup: 2
    - lines_out:
      - L45
      sources_out:
      - S3
      min_fault_a: 212.3
      floor_a: 111.85
      blind: false
      sGroup: 2
    - lines_out:
      - L45
      sources_out:
      - S6
      min_fault_a: 212.3
      floor_a: 111.85
      blind: false
      sGroup: 2
    - lines_out:
      - L47
      sources_out: []
      min_fault_a: 212.3
      floor_a: 111.85
      blind: false
      sGroup: 2
    - lines_out:
      - L47
      sources_out:
      - S1
      min_fault_a: 212.3
      floor_a: 111.85
      blind: false
      sGroup: 2
    - lines_out:
      - L47
      sources_out:
      - S2
      min_fault_a: 212.3
      floor_a: 111.85
      blind: false
      sGroup: 2
    - lines_out:
      - L47
      sources_out:
      - S3
      min_fault_a: 212.3
      floor_a: 111.85
      blind: false
      sGroup: 2
    - lines_out:
      - L47
      sources_out:
      - S6
      min_fault_a: 212.3
      floor_a: 111.85
      blind: false
      sGroup: 2
    - lines_out:
      - L49
      sources_out: []
      min_fault_a: 212.3
      floor_a: 111.85
      blind: false
      sGroup: 2
    - lines_out:
      - L49
      sources_out:
      - S1
      min_fault_a: 212.3
      floor_a: 111.85
      blind: false
      sGroup: 2
    - lines_out:
      - L49
      sources_out:
      - S2
      min_fault_a: 212.3
      floor_a: 111.85
      blind: false
      sGroup: 2
    - lines_out:
      - L49
      sources_out:
      - S3
      min_fault_a: 212.3
      floor_a: 111.85
      blind: false
      sGroup: 2
    - lines_out:
      - L49
      sources_out:
      - S6
      min_fault_a: 212.3
      floor_a: 111.85
      blind: false
      sGroup: 2
    - lines_out:
      - L56
      sources_out: []
      min_fault_a: 212.3
      floor_a: 111.85
      blind: false
      sGroup: 2
    - lines_out:
      - L56
      sources_out:
      - S1
      min_fault_a: 212.3
      floor_a: 111.85
      blind: false
      sGroup: 2
    - lines_out:
      - L56
      sources_out:
      - S2
      min_fault_a: 212.3
      floor_a: 111.85
      blind: false
      sGroup: 2
    - lines_out:
      - L56
      sources_out:
      - S3
      min_fault_a: 212.3
      floor_a: 111.85
      blind: false
      sGroup: 2
    - lines_out:
      - L56
      sources_out:
      - S6
      min_fault_a: 212.3
      floor_a: 111.85
      blind: false
      sGroup: 2
    - lines_out:
      - L611
      sources_out: []
      min_fault_a: 212.3
      floor_a: 111.85
      blind: false
      sGroup: 2
    - lines_out:
      - L611
      sources_out:
      - S1
      min_fault_a: 212.3
      floor_a: 111.85
      blind: false
      sGroup: 2
    - lines_out:
      - L611
      sources_out:
      - S2
      min_fault_a: 212.3
      floor_a: 111.85
      blind: false
      sGroup: 2
    - lines_out:
      - L611
      sources_out:
      - S3
      min_fault_a: 212.3
      floor_a: 111.85
      blind: false
      sGroup: 2
    - lines_out:
      - L611
      sources_out:
      - S6
      min_fault_a: 212.3
      floor_a: 111.85
      blind: false
      sGroup: 2
    - lines_out:
      - L612
      sources_out: []
      min_fault_a: 212.3
      floor_a: 111.85
      blind: false
      sGroup: 2
    - lines_out:
      - L612
      sources_out:
      - S1
      min_fault_a: 212.3
      floor_a: 111.85
      blind: false
      sGroup: 2
    - lines_out:
      - L612
      sources_out:
      - S2
      min_fault_a: 212.3
      floor_a: 111.85
      blind: false
      sGroup: 2
    - lines_out:
      - L612
      sources_out:
      - S3
      min_fault_a: 212.3
      floor_a: 111.85
      blind: false
      sGroup: 2
    - lines_out:
      - L612
      sources_out:
      - S6
      min_fault_a: 212.3
      floor_a: 111.85
      blind: false
      sGroup: 2
    - lines_out:
      - L613
      sources_out: []
      min_fault_a: 212.3
      floor_a: 111.85
      blind: false
      sGroup: 2
    - lines_out:
      - L613
      sources_out:
      - S1
      min_fault_a: 212.3
      floor_a: 111.85
      blind: false
      sGroup: 2
    - lines_out:
      - L613
      sources_out:
      - S2
      min_fault_a: 212.3
      floor_a: 111.85
      blind: false
      sGroup: 2
    - lines_out:
      - L613
      sources_out:
      - S3
      min_fault_a: 212.3
      floor_a: 111.85
      blind: false
      sGroup: 2
    - lines_out:
      - L613
      sources_out:
      - S6
      min_fault_a: 212.3
      floor_a: 111.85
      blind: false
      sGroup: 2
    - lines_out:
      - L79
      sources_out: []
      min_fault_a: 212.3
      floor_a: 111.85
      blind: false
      sGroup: 2
    - lines_out:
      - L79
      sources_out:
      - S1
      min_fault_a: 212.3
      floor_a: 111.85
      blind: false
      sGroup: 2
    - lines_out:
      - L79
      sources_out:
      - S2
      min_fault_a: 212.3
      floor_a: 111.85
      blind: false
      sGroup: 2
    - lines_out:
      - L79
      sources_out:
      - S3
      min_fault_a: 212.3
      floor_a: 111.85
      blind: false
      sGroup: 2
    - lines_out:
      - L79
      sources_out:
      - S6
      min_fault_a: 212.3
      floor_a: 111.85
      blind: false
      sGroup: 2
    - lines_out:
      - L910
      sources_out: []
      min_fault_a: 212.3
      floor_a: 111.85
      blind: false
      sGroup: 2
    - lines_out:
      - L910
      sources_out:
      - S1
      min_fault_a: 212.3
      floor_a: 111.85
      blind: false
      sGroup: 2
    - lines_out:
      - L910
      sources_out:
      - S2
      min_fault_a: 212.3
      floor_a: 111.85
      blind: false
      sGroup: 2
    - lines_out:
      - L910
      sources_out:
      - S3
      min_fault_a: 212.3
      floor_a: 111.85
      blind: false
      sGroup: 2
    - lines_out:
      - L910
      sources_out:
      - S6
      min_fault_a: 212.3
      floor_a: 111.85
      blind: false
      sGroup: 2
    - lines_out:
      - L914
      sources_out: []
      min_fault_a: 212.3
      floor_a: 111.85
      blind: false
      sGroup: 2
    - lines_out:
      - L914
      sources_out:
      - S1
      min_fault_a: 212.3
      floor_a: 111.85
      blind: false
      sGroup: 2
    - lines_out:
      - L914
      sources_out:
      - S2
      min_fault_a: 212.3
      floor_a: 111.85
      blind: false
      sGroup: 2
    - lines_out:
      - L914
      sources_out:
      - S3
      min_fault_a: 212.3
      floor_a: 111.85
      blind: false
      sGroup: 2
    - lines_out:
      - L914
      sources_out:
      - S6
      min_fault_a: 212.3
      floor_a: 111.85
      blind: false
      sGroup: 2
    - lines_out: []
      sources_out:
      - S1
      min_fault_a: 212.3
      floor_a: 71.27
      blind: false
      sGroup: 2
    - lines_out: []
      sources_out:
      - S2
      min_fault_a: 212.3
      floor_a: 73.31
      blind: false
      sGroup: 2
    - lines_out: []
      sources_out:
      - S3
      min_fault_a: 212.3
      floor_a: 73.31
      blind: false
      sGroup: 2
    - lines_out: []
      sources_out:
      - S6
      min_fault_a: 212.3
      floor_a: 73.31
      blind: false
      sGroup: 2
    - lines_out: []
      sources_out: []
      min_fault_a: 212.3
      floor_a: 71.27
      blind: false
      sGroup: 2
  R79:
    relay: R79
    width_a: 70.0
    groups:
    - sGroup: 1
      lower_a: 647.16
      upper_a: 717.16
      StrVal: 557.25
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 2
      lower_a: 577.16
      upper_a: 647.16
      StrVal: 479.95
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 3
      lower_a: 507.16
      upper_a: 577.16
      StrVal: 481.68
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 4
      lower_a: 437.16
      upper_a: 507.16
      StrVal: 436.88
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 5
      lower_a: 367.16
      upper_a: 437.16
      StrVal: 272.96
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 6
      lower_a: 484.83
      upper_a: 554.8299999999999
      StrVal: 484.83
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 7
      lower_a: 487.52
      upper_a: 557.52
      StrVal: 487.52
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 8
      lower_a: 489.29
      upper_a: 559.29
      StrVal: 489.29
      TmMult: 0.025
      curve: standard inverse/IEC
    selection:
    - lines_out:
      - L49
      sources_out:
      - S6
      min_fault_a: 717.16
      floor_a: 541.94
      blind: false
      sGroup: 1
    - lines_out:
      - L49
      sources_out:
      - S8
      min_fault_a: 707.01
      floor_a: 419.54
      blind: false
      sGroup: 1
    - lines_out:
      - L56
      sources_out:
      - S6
      min_fault_a: 658.34
      floor_a: 557.25
      blind: false
      sGroup: 1
    - lines_out:
      - L49
      sources_out: []
      min_fault_a: 619.57
      floor_a: 419.49
      blind: false
      sGroup: 2
    - lines_out:
      - L49
      sources_out:
      - S2
      min_fault_a: 595.35
      floor_a: 415.29
      blind: false
      sGroup: 2
    - lines_out:
      - L49
      sources_out:
      - S1
      min_fault_a: 592.25
      floor_a: 307.47
      blind: false
      sGroup: 2
    - lines_out:
      - L25
      sources_out:
      - S6
      min_fault_a: 590.42
      floor_a: 410.84
      blind: false
      sGroup: 2
    - lines_out:
      - L611
      sources_out:
      - S6
      min_fault_a: 589.67
      floor_a: 437.27
      blind: false
      sGroup: 2
    - lines_out:
      - L613
      sources_out:
      - S6
      min_fault_a: 583.56
      floor_a: 429.08
      blind: false
      sGroup: 2
    - lines_out:
      - L23
      sources_out:
      - S6
      min_fault_a: 582.92
      floor_a: 394.28
      blind: false
      sGroup: 2
    - lines_out:
      - L612
      sources_out:
      - S6
      min_fault_a: 582.68
      floor_a: 409.61
      blind: false
      sGroup: 2
    - lines_out: []
      sources_out:
      - S6
      min_fault_a: 580.49
      floor_a: 479.95
      blind: false
      sGroup: 2
    - lines_out:
      - L1213
      sources_out:
      - S6
      min_fault_a: 580.04
      floor_a: 421.32
      blind: false
      sGroup: 2
    - lines_out:
      - L15
      sources_out:
      - S6
      min_fault_a: 577.26
      floor_a: 412.26
      blind: false
      sGroup: 2
    - lines_out:
      - L1011
      sources_out:
      - S6
      min_fault_a: 575.14
      floor_a: 481.68
      blind: false
      sGroup: 3
    - lines_out:
      - L1314
      sources_out:
      - S6
      min_fault_a: 574.0
      floor_a: 478.3
      blind: false
      sGroup: 3
    - lines_out:
      - L45
      sources_out:
      - S6
      min_fault_a: 569.19
      floor_a: 382.56
      blind: false
      sGroup: 3
    - lines_out:
      - L12
      sources_out:
      - S6
      min_fault_a: 565.38
      floor_a: 377.78
      blind: false
      sGroup: 3
    - lines_out:
      - L914
      sources_out:
      - S6
      min_fault_a: 560.1
      floor_a: 539.23
      blind: true
      sGroup: 1
    - lines_out:
      - L910
      sources_out:
      - S6
      min_fault_a: 559.82
      floor_a: 541.98
      blind: true
      sGroup: 1
    - lines_out:
      - L34
      sources_out:
      - S6
      min_fault_a: 559.02
      floor_a: 366.58
      blind: false
      sGroup: 3
    - lines_out:
      - L24
      sources_out:
      - S6
      min_fault_a: 557.79
      floor_a: 364.33
      blind: false
      sGroup: 3
    - lines_out:
      - L611
      sources_out:
      - S1
      min_fault_a: 547.68
      floor_a: 287.35
      blind: false
      sGroup: 3
    - lines_out:
      - L611
      sources_out: []
      min_fault_a: 535.95
      floor_a: 380.12
      blind: false
      sGroup: 3
    - lines_out:
      - L49
      sources_out:
      - S3
      min_fault_a: 535.35
      floor_a: 431.26
      blind: false
      sGroup: 3
    - lines_out:
      - L1314
      sources_out:
      - S1
      min_fault_a: 533.41
      floor_a: 302.47
      blind: false
      sGroup: 3
    - lines_out:
      - L1011
      sources_out:
      - S1
      min_fault_a: 531.92
      floor_a: 309.41
      blind: false
      sGroup: 3
    - lines_out:
      - L613
      sources_out:
      - S1
      min_fault_a: 531.81
      floor_a: 260.82
      blind: false
      sGroup: 3
    - lines_out:
      - L25
      sources_out:
      - S1
      min_fault_a: 530.9
      floor_a: 251.49
      blind: false
      sGroup: 3
    - lines_out:
      - L47
      sources_out:
      - S1
      min_fault_a: 528.6
      floor_a: 261.8
      blind: false
      sGroup: 3
    - lines_out:
      - L612
      sources_out:
      - S1
      min_fault_a: 528.49
      floor_a: 252.71
      blind: false
      sGroup: 3
    - lines_out:
      - L23
      sources_out:
      - S1
      min_fault_a: 528.35
      floor_a: 246.3
      blind: false
      sGroup: 3
    - lines_out:
      - L12
      sources_out:
      - S1
      min_fault_a: 527.05
      floor_a: 243.47
      blind: false
      sGroup: 3
    - lines_out:
      - L15
      sources_out:
      - S1
      min_fault_a: 527.05
      floor_a: 243.47
      blind: false
      sGroup: 3
    - lines_out:
      - L1213
      sources_out:
      - S1
      min_fault_a: 525.48
      floor_a: 268.28
      blind: false
      sGroup: 3
    - lines_out:
      - L611
      sources_out:
      - S2
      min_fault_a: 525.47
      floor_a: 392.25
      blind: false
      sGroup: 3
    - lines_out: []
      sources_out:
      - S1
      min_fault_a: 524.9
      floor_a: 414.72
      blind: false
      sGroup: 3
    - lines_out:
      - L45
      sources_out:
      - S1
      min_fault_a: 524.23
      floor_a: 241.91
      blind: false
      sGroup: 3
    - lines_out:
      - L47
      sources_out: []
      min_fault_a: 523.11
      floor_a: 244.07
      blind: false
      sGroup: 3
    - lines_out:
      - L1314
      sources_out: []
      min_fault_a: 522.51
      floor_a: 422.0
      blind: false
      sGroup: 3
    - lines_out:
      - L56
      sources_out:
      - S1
      min_fault_a: 521.81
      floor_a: 232.72
      blind: false
      sGroup: 3
    - lines_out:
      - L1011
      sources_out: []
      min_fault_a: 520.98
      floor_a: 425.48
      blind: false
      sGroup: 3
    - lines_out:
      - L47
      sources_out:
      - S2
      min_fault_a: 520.69
      floor_a: 246.35
      blind: false
      sGroup: 3
    - lines_out:
      - L613
      sources_out: []
      min_fault_a: 520.48
      floor_a: 375.48
      blind: false
      sGroup: 3
    - lines_out:
      - L12
      sources_out: []
      min_fault_a: 519.97
      floor_a: 241.06
      blind: false
      sGroup: 3
    - lines_out:
      - L25
      sources_out: []
      min_fault_a: 519.81
      floor_a: 245.35
      blind: false
      sGroup: 3
    - lines_out:
      - L914
      sources_out:
      - S1
      min_fault_a: 519.07
      floor_a: 312.9
      blind: false
      sGroup: 3
    - lines_out:
      - L47
      sources_out:
      - S3
      min_fault_a: 519.0
      floor_a: 247.97
      blind: false
      sGroup: 3
    - lines_out:
      - L23
      sources_out: []
      min_fault_a: 518.99
      floor_a: 241.73
      blind: false
      sGroup: 3
    - lines_out:
      - L56
      sources_out:
      - S8
      min_fault_a: 518.65
      floor_a: 358.43
      blind: false
      sGroup: 3
    - lines_out:
      - L612
      sources_out: []
      min_fault_a: 517.13
      floor_a: 356.67
      blind: false
      sGroup: 3
    - lines_out:
      - L910
      sources_out:
      - S1
      min_fault_a: 516.22
      floor_a: 310.78
      blind: false
      sGroup: 3
    - lines_out:
      - L24
      sources_out:
      - S1
      min_fault_a: 516.09
      floor_a: 227.02
      blind: false
      sGroup: 3
    - lines_out:
      - L78
      sources_out:
      - S6
      min_fault_a: 515.99
      floor_a: 296.44
      blind: false
      sGroup: 3
    - lines_out:
      - L45
      sources_out: []
      min_fault_a: 514.72
      floor_a: 238.48
      blind: false
      sGroup: 3
    - lines_out:
      - L1213
      sources_out: []
      min_fault_a: 514.37
      floor_a: 363.49
      blind: false
      sGroup: 3
    - lines_out:
      - L47
      sources_out:
      - S6
      min_fault_a: 513.99
      floor_a: 253.0
      blind: false
      sGroup: 3
    - lines_out:
      - L15
      sources_out: []
      min_fault_a: 513.79
      floor_a: 233.87
      blind: false
      sGroup: 3
    - lines_out: []
      sources_out: []
      min_fault_a: 513.77
      floor_a: 425.07
      blind: false
      sGroup: 3
    - lines_out:
      - L611
      sources_out:
      - S3
      min_fault_a: 513.05
      floor_a: 445.83
      blind: false
      sGroup: 3
    - lines_out:
      - L1314
      sources_out:
      - S2
      min_fault_a: 512.41
      floor_a: 426.26
      blind: false
      sGroup: 3
    - lines_out:
      - L34
      sources_out:
      - S1
      min_fault_a: 511.77
      floor_a: 221.05
      blind: false
      sGroup: 3
    - lines_out:
      - L1011
      sources_out:
      - S2
      min_fault_a: 510.67
      floor_a: 427.37
      blind: false
      sGroup: 3
    - lines_out:
      - L613
      sources_out:
      - S2
      min_fault_a: 509.41
      floor_a: 383.74
      blind: false
      sGroup: 3
    - lines_out:
      - L23
      sources_out:
      - S2
      min_fault_a: 509.0
      floor_a: 229.12
      blind: false
      sGroup: 3
    - lines_out:
      - L914
      sources_out: []
      min_fault_a: 508.22
      floor_a: 470.0
      blind: false
      sGroup: 3
    - lines_out:
      - L56
      sources_out: []
      min_fault_a: 506.15
      floor_a: 372.01
      blind: false
      sGroup: 4
    - lines_out:
      - L612
      sources_out:
      - S2
      min_fault_a: 505.9
      floor_a: 373.88
      blind: false
      sGroup: 4
    - lines_out:
      - L910
      sources_out: []
      min_fault_a: 505.23
      floor_a: 470.67
      blind: true
      sGroup: 2
    - lines_out:
      - L24
      sources_out: []
      min_fault_a: 505.1
      floor_a: 221.88
      blind: false
      sGroup: 4
    - lines_out:
      - L25
      sources_out:
      - S2
      min_fault_a: 504.06
      floor_a: 221.2
      blind: false
      sGroup: 4
    - lines_out:
      - L1213
      sources_out:
      - S2
      min_fault_a: 503.16
      floor_a: 367.13
      blind: false
      sGroup: 4
    - lines_out:
      - L15
      sources_out:
      - S2
      min_fault_a: 502.6
      floor_a: 225.84
      blind: false
      sGroup: 4
    - lines_out: []
      sources_out:
      - S2
      min_fault_a: 502.48
      floor_a: 422.57
      blind: false
      sGroup: 4
    - lines_out:
      - L34
      sources_out: []
      min_fault_a: 500.91
      floor_a: 286.3
      blind: false
      sGroup: 4
    - lines_out:
      - L1314
      sources_out:
      - S3
      min_fault_a: 500.47
      floor_a: 484.83
      blind: true
      sGroup: 6
    - lines_out:
      - L45
      sources_out:
      - S2
      min_fault_a: 498.89
      floor_a: 215.11
      blind: false
      sGroup: 4
    - lines_out:
      - L1011
      sources_out:
      - S3
      min_fault_a: 498.4
      floor_a: 489.29
      blind: true
      sGroup: 8
    - lines_out:
      - L914
      sources_out:
      - S2
      min_fault_a: 498.28
      floor_a: 515.83
      blind: true
      sGroup: 1
    - lines_out:
      - L56
      sources_out:
      - S2
      min_fault_a: 497.8
      floor_a: 345.6
      blind: false
      sGroup: 4
    - lines_out:
      - L24
      sources_out:
      - S2
      min_fault_a: 497.42
      floor_a: 212.85
      blind: false
      sGroup: 4
    - lines_out:
      - L613
      sources_out:
      - S3
      min_fault_a: 495.95
      floor_a: 436.88
      blind: false
      sGroup: 4
    - lines_out:
      - L910
      sources_out:
      - S2
      min_fault_a: 495.1
      floor_a: 516.87
      blind: true
      sGroup: 1
    - lines_out:
      - L12
      sources_out:
      - S2
      min_fault_a: 494.08
      floor_a: 206.75
      blind: false
      sGroup: 4
    - lines_out:
      - L612
      sources_out:
      - S3
      min_fault_a: 492.15
      floor_a: 415.21
      blind: false
      sGroup: 4
    - lines_out:
      - L25
      sources_out:
      - S3
      min_fault_a: 491.72
      floor_a: 255.67
      blind: false
      sGroup: 4
    - lines_out:
      - L1314
      sources_out:
      - S8
      min_fault_a: 491.24
      floor_a: 445.51
      blind: true
      sGroup: 2
    - lines_out:
      - L56
      sources_out:
      - S3
      min_fault_a: 491.0
      floor_a: 359.11
      blind: false
      sGroup: 4
    - lines_out:
      - L34
      sources_out:
      - S2
      min_fault_a: 490.71
      floor_a: 296.83
      blind: false
      sGroup: 4
    - lines_out:
      - L1213
      sources_out:
      - S3
      min_fault_a: 489.44
      floor_a: 425.33
      blind: false
      sGroup: 4
    - lines_out: []
      sources_out:
      - S3
      min_fault_a: 488.63
      floor_a: 487.52
      blind: true
      sGroup: 7
    - lines_out:
      - L914
      sources_out:
      - S3
      min_fault_a: 486.49
      floor_a: 534.89
      blind: true
      sGroup: 1
    - lines_out:
      - L611
      sources_out:
      - S8
      min_fault_a: 483.75
      floor_a: 398.65
      blind: false
      sGroup: 4
    - lines_out:
      - L15
      sources_out:
      - S3
      min_fault_a: 483.23
      floor_a: 206.81
      blind: false
      sGroup: 4
    - lines_out:
      - L910
      sources_out:
      - S3
      min_fault_a: 482.99
      floor_a: 532.89
      blind: true
      sGroup: 1
    - lines_out:
      - L914
      sources_out:
      - S8
      min_fault_a: 482.72
      floor_a: 510.06
      blind: true
      sGroup: 1
    - lines_out:
      - L34
      sources_out:
      - S3
      min_fault_a: 482.65
      floor_a: 296.94
      blind: false
      sGroup: 4
    - lines_out:
      - L23
      sources_out:
      - S3
      min_fault_a: 480.42
      floor_a: 255.08
      blind: false
      sGroup: 4
    - lines_out:
      - L1011
      sources_out:
      - S8
      min_fault_a: 479.04
      floor_a: 450.7
      blind: true
      sGroup: 2
    - lines_out:
      - L12
      sources_out:
      - S3
      min_fault_a: 477.53
      floor_a: 180.87
      blind: false
      sGroup: 4
    - lines_out:
      - L45
      sources_out:
      - S3
      min_fault_a: 471.43
      floor_a: 177.32
      blind: false
      sGroup: 4
    - lines_out:
      - L24
      sources_out:
      - S3
      min_fault_a: 471.35
      floor_a: 217.45
      blind: false
      sGroup: 4
    - lines_out:
      - L25
      sources_out:
      - S8
      min_fault_a: 471.02
      floor_a: 202.83
      blind: false
      sGroup: 4
    - lines_out:
      - L910
      sources_out:
      - S8
      min_fault_a: 468.21
      floor_a: 510.42
      blind: true
      sGroup: 1
    - lines_out:
      - L613
      sources_out:
      - S8
      min_fault_a: 457.49
      floor_a: 390.61
      blind: false
      sGroup: 4
    - lines_out:
      - L23
      sources_out:
      - S8
      min_fault_a: 454.01
      floor_a: 209.89
      blind: false
      sGroup: 4
    - lines_out:
      - L612
      sources_out:
      - S8
      min_fault_a: 453.67
      floor_a: 373.39
      blind: false
      sGroup: 4
    - lines_out:
      - L1213
      sources_out:
      - S8
      min_fault_a: 450.97
      floor_a: 376.88
      blind: false
      sGroup: 4
    - lines_out:
      - L78
      sources_out: []
      min_fault_a: 450.15
      floor_a: 163.31
      blind: false
      sGroup: 4
    - lines_out:
      - L78
      sources_out:
      - S8
      min_fault_a: 450.15
      floor_a: 194.72
      blind: false
      sGroup: 4
    - lines_out: []
      sources_out:
      - S8
      min_fault_a: 450.15
      floor_a: 448.77
      blind: true
      sGroup: 2
    - lines_out:
      - L15
      sources_out:
      - S8
      min_fault_a: 449.83
      floor_a: 171.87
      blind: false
      sGroup: 4
    - lines_out:
      - L12
      sources_out:
      - S8
      min_fault_a: 449.72
      floor_a: 139.54
      blind: false
      sGroup: 4
    - lines_out:
      - L45
      sources_out:
      - S8
      min_fault_a: 442.8
      floor_a: 137.08
      blind: false
      sGroup: 4
    - lines_out:
      - L78
      sources_out:
      - S2
      min_fault_a: 438.11
      floor_a: 150.76
      blind: false
      sGroup: 4
    - lines_out:
      - L24
      sources_out:
      - S8
      min_fault_a: 435.78
      floor_a: 178.67
      blind: false
      sGroup: 5
    - lines_out:
      - L34
      sources_out:
      - S8
      min_fault_a: 434.41
      floor_a: 272.96
      blind: false
      sGroup: 5
    - lines_out:
      - L78
      sources_out:
      - S1
      min_fault_a: 427.1
      floor_a: 124.71
      blind: false
      sGroup: 5
    - lines_out:
      - L78
      sources_out:
      - S3
      min_fault_a: 423.62
      floor_a: 123.96
      blind: false
      sGroup: 5
    - lines_out:
      - L47
      sources_out:
      - S8
      min_fault_a: 381.08
      floor_a: 141.5
      blind: false
      sGroup: 5
  R87:
    relay: R87
    width_a: 5.0
    groups:
    - sGroup: 1
      lower_a: 50.0
      upper_a: 55.0
      StrVal: 50.0
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 2
      lower_a: 964.51
      upper_a: 969.51
      StrVal: 964.51
      TmMult: 0.025
      curve: standard inverse/IEC
    selection:
    - lines_out:
      - L1011
      sources_out: []
      min_fault_a: 959.68
      floor_a: 964.51
      blind: true
      sGroup: 2
    - lines_out:
      - L1011
      sources_out:
      - S1
      min_fault_a: 959.68
      floor_a: 964.51
      blind: true
      sGroup: 2
    - lines_out:
      - L1011
      sources_out:
      - S2
      min_fault_a: 959.68
      floor_a: 964.51
      blind: true
      sGroup: 2
    - lines_out:
      - L1011
      sources_out:
      - S3
      min_fault_a: 959.68
      floor_a: 964.51
      blind: true
      sGroup: 2
    - lines_out:
      - L1011
      sources_out:
      - S6
      min_fault_a: 959.68
      floor_a: 964.51
      blind: true
      sGroup: 2
    - lines_out:
      - L12
      sources_out: []
      min_fault_a: 959.68
      floor_a: 964.51
      blind: true
      sGroup: 2
    - lines_out:
      - L12
      sources_out:
      - S1
      min_fault_a: 959.68
      floor_a: 964.51
      blind: true
      sGroup: 2
    - lines_out:
      - L12
      sources_out:
      - S2
      min_fault_a: 959.68
      floor_a: 964.51
      blind: true
      sGroup: 2
    - lines_out:
      - L12
      sources_out:
      - S3
      min_fault_a: 959.68
      floor_a: 964.51
      blind: true
      sGroup: 2
    - lines_out:
      - L12
      sources_out:
      - S6
      min_fault_a: 959.68
      floor_a: 964.51
      blind: true
      sGroup: 2
    - lines_out:
      - L1213
      sources_out: []
      min_fault_a: 959.68
      floor_a: 964.51
      blind: true
      sGroup: 2
    - lines_out:
      - L1213
      sources_out:
      - S1
      min_fault_a: 959.68
      floor_a: 964.51
      blind: true
      sGroup: 2
    - lines_out:
      - L1213
      sources_out:
      - S2
      min_fault_a: 959.68
      floor_a: 964.51
      blind: true
      sGroup: 2
    - lines_out:
      - L1213
      sources_out:
      - S3
      min_fault_a: 959.68
      floor_a: 964.51
      blind: true
      sGroup: 2
    - lines_out:
      - L1213
      sources_out:
      - S6
      min_fault_a: 959.68
      floor_a: 964.51
      blind: true
      sGroup: 2
    - lines_out:
      - L1314
      sources_out: []
      min_fault_a: 959.68
      floor_a: 964.51
      blind: true
      sGroup: 2
    - lines_out:
      - L1314
      sources_out:
      - S1
      min_fault_a: 959.68
      floor_a: 964.51
      blind: true
      sGroup: 2
    - lines_out:
      - L1314
      sources_out:
      - S2
      min_fault_a: 959.68
      floor_a: 964.51
      blind: true
      sGroup: 2
    - lines_out:
      - L1314
      sources_out:
      - S3
      min_fault_a: 959.68
      floor_a: 964.51
      blind: true
      sGroup: 2
    - lines_out:
      - L1314
      sources_out:
      - S6
      min_fault_a: 959.68
      floor_a: 964.51
      blind: true
      sGroup: 2
    - lines_out:
      - L15
      sources_out: []
      min_fault_a: 959.68
      floor_a: 964.51
      blind: true
      sGroup: 2
    - lines_out:
      - L15
      sources_out:
      - S1
      min_fault_a: 959.68
      floor_a: 964.51
      blind: true
      sGroup: 2
    - lines_out:
      - L15
      sources_out:
      - S2
      min_fault_a: 959.68
      floor_a: 964.51
      blind: true
      sGroup: 2
    - lines_out:
      - L15
      sources_out:
      - S3
      min_fault_a: 959.68
      floor_a: 964.51
      blind: true
      sGroup: 2
    - lines_out:
      - L15
      sources_out:
      - S6
      min_fault_a: 959.68
      floor_a: 964.51
      blind: true
      sGroup: 2
    - lines_out:
      - L23
      sources_out: []
      min_fault_a: 959.68
      floor_a: 964.51
      blind: true
      sGroup: 2
    - lines_out:
      - L23
      sources_out:
      - S1
      min_fault_a: 959.68
      floor_a: 964.51
      blind: true
      sGroup: 2
    - lines_out:
      - L23
      sources_out:
      - S2
      min_fault_a: 959.68
      floor_a: 964.51
      blind: true
      sGroup: 2
    - lines_out:
      - L23
      sources_out:
      - S3
      min_fault_a: 959.68
      floor_a: 964.51
      blind: true
      sGroup: 2
    - lines_out:
      - L23
      sources_out:
      - S6
      min_fault_a: 959.68
      floor_a: 964.51
      blind: true
      sGroup: 2
    - lines_out:
      - L24
      sources_out: []
      min_fault_a: 959.68
      floor_a: 964.51
      blind: true
      sGroup: 2
    - lines_out:
      - L24
      sources_out:
      - S1
      min_fault_a: 959.68
      floor_a: 964.51
      blind: true
      sGroup: 2
    - lines_out:
      - L24
      sources_out:
      - S2
      min_fault_a: 959.68
      floor_a: 964.51
      blind: true
      sGroup: 2
    - lines_out:
      - L24
      sources_out:
      - S3
      min_fault_a: 959.68
      floor_a: 964.51
      blind: true
      sGroup: 2
    - lines_out:
      - L24
      sources_out:
      - S6
      min_fault_a: 959.68
      floor_a: 964.51
      blind: true
      sGroup: 2
    - lines_out:
      - L25
      sources_out: []
      min_fault_a: 959.68
      floor_a: 964.51
      blind: true
      sGroup: 2
    - lines_out:
      - L25
      sources_out:
      - S1
      min_fault_a: 959.68
      floor_a: 964.51
      blind: true
      sGroup: 2
    - lines_out:
      - L25
      sources_out:
      - S2
      min_fault_a: 959.68
      floor_a: 964.51
      blind: true
      sGroup: 2
    - lines_out:
      - L25
      sources_out:
      - S3
      min_fault_a: 959.68
      floor_a: 964.51
      blind: true
      sGroup: 2
    - lines_out:
      - L25
      sources_out:
      - S6
      min_fault_a: 959.68
      floor_a: 964.51
      blind: true
      sGroup: 2
    - lines_out:
      - L34
      sources_out: []
      min_fault_a: 959.68
      floor_a: 964.51
      blind: true
      sGroup: 2
    - lines_out:
      - L34
      sources_out:
      - S1
      min_fault_a: 959.68
      floor_a: 964.51
      blind: true
      sGroup: 2
    - lines_out:
      - L34
      sources_out:
      - S2
      min_fault_a: 959.68
      floor_a: 964.51
      blind: true
      sGroup: 2
    - lines_out:
      - L34
      sources_out:
      - S3
      min_fault_a: 959.68
      floor_a: 964.51
      blind: true
      sGroup: 2
    - lines_out:
      - L34
      sources_out:
      - S6
      min_fault_a: 959.68
      floor_a: 964.51
      blind: true
      sGroup: 2
    - lines_out:
      - L45
      sources_out: []
      min_fault_a: 959.68
      floor_a: 964.51
      blind: true
      sGroup: 2
    - lines_out:
      - L45
      sources_out:
      - S1
      min_fault_a: 959.68
      floor_a: 964.51
      blind: true
      sGroup: 2
    - lines_out:
      - L45
      sources_out:
      - S2
      min_fault_a: 959.68
      floor_a: 964.51
      blind: true
      sGroup: 2
    - lines_out:
      - L45
      sources_out:
      - S3
      min_fault_a: 959.68
      floor_a: 964.51
      blind: true
      sGroup: 2
    - lines_out:
      - L45
      sources_out:
      - S6
      min_fault_a: 959.68
      floor_a: 964.51
      blind: true
      sGroup: 2
    - lines_out:
      - L47
      sources_out: []
      min_fault_a: 959.68
      floor_a: 964.51
      blind: true
      sGroup: 2
    - lines_out:
      - L47
      sources_out:
      - S1
      min_fault_a: 959.68
      floor_a: 964.51
      blind: true
      sGroup: 2
    - lines_out:
      - L47
      sources_out:
      - S2
      min_fault_a: 959.68
      floor_a: 964.51
      blind: true
      sGroup: 2
    - lines_out:
      - L47
      sources_out:
      - S3
      min_fault_a: 959.68
      floor_a: 964.51
      blind: true
      sGroup: 2
    - lines_out:
      - L47
      sources_out:
      - S6
      min_fault_a: 959.68
      floor_a: 964.51
      blind: true
      sGroup: 2
    - lines_out:
      - L49
      sources_out: []
      min_fault_a: 959.68
      floor_a: 964.51
      blind: true
      sGroup: 2
    - lines_out:
      - L49
      sources_out:
      - S1
      min_fault_a: 959.68
      floor_a: 964.51
      blind: true
      sGroup: 2
    - lines_out:
      - L49
      sources_out:
      - S2
      min_fault_a: 959.68
      floor_a: 964.51
      blind: true
      sGroup: 2
    - lines_out:
      - L49
      sources_out:
      - S3
      min_fault_a: 959.68
      floor_a: 964.51
      blind: true
      sGroup: 2
    - lines_out:
      - L49
      sources_out:
      - S6
      min_fault_a: 959.68
      floor_a: 964.51
      blind: true
      sGroup: 2
    - lines_out:
      - L56
      sources_out: []
      min_fault_a: 959.68
      floor_a: 964.51
      blind: true
      sGroup: 2
    - lines_out:
      - L56
      sources_out:
      - S1
      min_fault_a: 959.68
      floor_a: 964.51
      blind: true
      sGroup: 2
    - lines_out:
      - L56
      sources_out:
      - S2
      min_fault_a: 959.68
      floor_a: 964.51
      blind: true
      sGroup: 2
    - lines_out:
      - L56
      sources_out:
      - S3
      min_fault_a: 959.68
      floor_a: 964.51
      blind: true
      sGroup: 2
    - lines_out:
      - L56
      sources_out:
      - S6
      min_fault_a: 959.68
      floor_a: 964.51
      blind: true
      sGroup: 2
    - lines_out:
      - L611
      sources_out: []
      min_fault_a: 959.68
      floor_a: 964.51
      blind: true
      sGroup: 2
    - lines_out:
      - L611
      sources_out:
      - S1
      min_fault_a: 959.68
      floor_a: 964.51
      blind: true
      sGroup: 2
    - lines_out:
      - L611
      sources_out:
      - S2
      min_fault_a: 959.68
      floor_a: 964.51
      blind: true
      sGroup: 2
    - lines_out:
      - L611
      sources_out:
      - S3
      min_fault_a: 959.68
      floor_a: 964.51
      blind: true
      sGroup: 2
    - lines_out:
      - L611
      sources_out:
      - S6
      min_fault_a: 959.68
      floor_a: 964.51
      blind: true
      sGroup: 2
    - lines_out:
      - L612
      sources_out: []
      min_fault_a: 959.68
      floor_a: 964.51
      blind: true
      sGroup: 2
    - lines_out:
      - L612
      sources_out:
      - S1
      min_fault_a: 959.68
      floor_a: 964.51
      blind: true
      sGroup: 2
    - lines_out:
      - L612
      sources_out:
      - S2
      min_fault_a: 959.68
      floor_a: 964.51
      blind: true
      sGroup: 2
    - lines_out:
      - L612
      sources_out:
      - S3
      min_fault_a: 959.68
      floor_a: 964.51
      blind: true
      sGroup: 2
    - lines_out:
      - L612
      sources_out:
      - S6
      min_fault_a: 959.68
      floor_a: 964.51
      blind: true
      sGroup: 2
    - lines_out:
      - L613
      sources_out: []
      min_fault_a: 959.68
      floor_a: 964.51
      blind: true
      sGroup: 2
    - lines_out:
      - L613
      sources_out:
      - S1
      min_fault_a: 959.68
      floor_a: 964.51
      blind: true
      sGroup: 2
    - lines_out:
      - L613
      sources_out:
      - S2
      min_fault_a: 959.68
      floor_a: 964.51
      blind: true
      sGroup: 2
    - lines_out:
      - L613
      sources_out:
      - S3
      min_fault_a: 959.68
      floor_a: 964.51
      blind: true
      sGroup: 2
    - lines_out:
      - L613
      sources_out:
      - S6
      min_fault_a: 959.68
      floor_a: 964.51
      blind: true
      sGroup: 2
    - lines_out:
      - L79
      sources_out: []
      min_fault_a: 959.68
      floor_a: 964.51
      blind: true
      sGroup: 2
    - lines_out:
      - L79
      sources_out:
      - S1
      min_fault_a: 959.68
      floor_a: 964.51
      blind: true
      sGroup: 2
    - lines_out:
      - L79
      sources_out:
      - S2
      min_fault_a: 959.68
      floor_a: 964.51
      blind: true
      sGroup: 2
    - lines_out:
      - L79
      sources_out:
      - S3
      min_fault_a: 959.68
      floor_a: 964.51
      blind: true
      sGroup: 2
    - lines_out:
      - L79
      sources_out:
      - S6
      min_fault_a: 959.68
      floor_a: 964.51
      blind: true
      sGroup: 2
    - lines_out:
      - L910
      sources_out: []
      min_fault_a: 959.68
      floor_a: 964.51
      blind: true
      sGroup: 2
    - lines_out:
      - L910
      sources_out:
      - S1
      min_fault_a: 959.68
      floor_a: 964.51
      blind: true
      sGroup: 2
    - lines_out:
      - L910
      sources_out:
      - S2
      min_fault_a: 959.68
      floor_a: 964.51
      blind: true
      sGroup: 2
    - lines_out:
      - L910
      sources_out:
      - S3
      min_fault_a: 959.68
      floor_a: 964.51
      blind: true
      sGroup: 2
    - lines_out:
      - L910
      sources_out:
      - S6
      min_fault_a: 959.68
      floor_a: 964.51
      blind: true
      sGroup: 2
    - lines_out:
      - L914
      sources_out: []
      min_fault_a: 959.68
      floor_a: 964.51
      blind: true
      sGroup: 2
    - lines_out:
      - L914
      sources_out:
      - S1
      min_fault_a: 959.68
      floor_a: 964.51
      blind: true
      sGroup: 2
    - lines_out:
      - L914
      sources_out:
      - S2
      min_fault_a: 959.68
      floor_a: 964.51
      blind: true
      sGroup: 2
    - lines_out:
      - L914
      sources_out:
      - S3
      min_fault_a: 959.68
      floor_a: 964.51
      blind: true
      sGroup: 2
    - lines_out:
      - L914
      sources_out:
      - S6
      min_fault_a: 959.68
      floor_a: 964.51
      blind: true
      sGroup: 2
    - lines_out: []
      sources_out:
      - S1
      min_fault_a: 959.68
      floor_a: 964.51
      blind: true
      sGroup: 2
    - lines_out: []
      sources_out:
      - S2
      min_fault_a: 959.68
      floor_a: 964.51
      blind: true
      sGroup: 2
    - lines_out: []
      sources_out:
      - S3
      min_fault_a: 959.68
      floor_a: 964.51
      blind: true
      sGroup: 2
    - lines_out: []
      sources_out:
      - S6
      min_fault_a: 959.68
      floor_a: 964.51
      blind: true
      sGroup: 2
    - lines_out: []
      sources_out: []
      min_fault_a: 959.68
      floor_a: 964.51
      blind: true
      sGroup: 2
    - lines_out:
      - L1011
      sources_out:
      - S8
      min_fault_a: 2.38
      floor_a: 50.0
      blind: true
      sGroup: 1
    - lines_out:
      - L12
      sources_out:
      - S8
      min_fault_a: 2.38
      floor_a: 50.0
      blind: true
      sGroup: 1
    - lines_out:
      - L1213
      sources_out:
      - S8
      min_fault_a: 2.38
      floor_a: 50.0
      blind: true
      sGroup: 1
    - lines_out:
      - L1314
      sources_out:
      - S8
      min_fault_a: 2.38
      floor_a: 50.0
      blind: true
      sGroup: 1
    - lines_out:
      - L15
      sources_out:
      - S8
      min_fault_a: 2.38
      floor_a: 50.0
      blind: true
      sGroup: 1
    - lines_out:
      - L23
      sources_out:
      - S8
      min_fault_a: 2.38
      floor_a: 50.0
      blind: true
      sGroup: 1
    - lines_out:
      - L24
      sources_out:
      - S8
      min_fault_a: 2.38
      floor_a: 50.0
      blind: true
      sGroup: 1
    - lines_out:
      - L25
      sources_out:
      - S8
      min_fault_a: 2.38
      floor_a: 50.0
      blind: true
      sGroup: 1
    - lines_out:
      - L34
      sources_out:
      - S8
      min_fault_a: 2.38
      floor_a: 50.0
      blind: true
      sGroup: 1
    - lines_out:
      - L45
      sources_out:
      - S8
      min_fault_a: 2.38
      floor_a: 50.0
      blind: true
      sGroup: 1
    - lines_out:
      - L47
      sources_out:
      - S8
      min_fault_a: 2.38
      floor_a: 50.0
      blind: true
      sGroup: 1
    - lines_out:
      - L49
      sources_out:
      - S8
      min_fault_a: 2.38
      floor_a: 50.0
      blind: true
      sGroup: 1
    - lines_out:
      - L56
      sources_out:
      - S8
      min_fault_a: 2.38
      floor_a: 50.0
      blind: true
      sGroup: 1
    - lines_out:
      - L611
      sources_out:
      - S8
      min_fault_a: 2.38
      floor_a: 50.0
      blind: true
      sGroup: 1
    - lines_out:
      - L612
      sources_out:
      - S8
      min_fault_a: 2.38
      floor_a: 50.0
      blind: true
      sGroup: 1
    - lines_out:
      - L613
      sources_out:
      - S8
      min_fault_a: 2.38
      floor_a: 50.0
      blind: true
      sGroup: 1
    - lines_out:
      - L79
      sources_out:
      - S8
      min_fault_a: 2.38
      floor_a: 50.0
      blind: true
      sGroup: 1
    - lines_out:
      - L910
      sources_out:
      - S8
      min_fault_a: 2.38
      floor_a: 50.0
      blind: true
      sGroup: 1
    - lines_out:
      - L914
      sources_out:
      - S8
      min_fault_a: 2.38
      floor_a: 50.0
      blind: true
      sGroup: 1
    - lines_out: []
      sources_out:
      - S8
      min_fault_a: 2.38
      floor_a: 50.0
      blind: true
      sGroup: 1
  R910:
    relay: R910
    width_a: 110.0
    groups:
    - sGroup: 1
      lower_a: 994.92
      upper_a: 1104.92
      StrVal: 725.62
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 2
      lower_a: 884.92
      upper_a: 994.92
      StrVal: 788.08
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 3
      lower_a: 774.92
      upper_a: 884.92
      StrVal: 387.46
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 4
      lower_a: 664.92
      upper_a: 774.92
      StrVal: 501.96
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 5
      lower_a: 554.92
      upper_a: 664.92
      StrVal: 493.33
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 6
      lower_a: 444.92
      upper_a: 554.92
      StrVal: 253.24
      TmMult: 0.025
      curve: standard inverse/IEC
    selection:
    - lines_out:
      - L611
      sources_out:
      - S8
      min_fault_a: 1104.92
      floor_a: 455.19
      blind: false
      sGroup: 1
    - lines_out:
      - L1011
      sources_out:
      - S8
      min_fault_a: 1055.77
      floor_a: 725.62
      blind: false
      sGroup: 1
    - lines_out:
      - L611
      sources_out: []
      min_fault_a: 1030.04
      floor_a: 441.77
      blind: false
      sGroup: 1
    - lines_out:
      - L611
      sources_out:
      - S1
      min_fault_a: 993.25
      floor_a: 347.41
      blind: false
      sGroup: 2
    - lines_out:
      - L611
      sources_out:
      - S2
      min_fault_a: 992.25
      floor_a: 450.29
      blind: false
      sGroup: 2
    - lines_out:
      - L1011
      sources_out: []
      min_fault_a: 977.15
      floor_a: 705.04
      blind: false
      sGroup: 2
    - lines_out:
      - L611
      sources_out:
      - S3
      min_fault_a: 953.94
      floor_a: 497.21
      blind: false
      sGroup: 2
    - lines_out:
      - L611
      sources_out:
      - S6
      min_fault_a: 951.66
      floor_a: 503.81
      blind: false
      sGroup: 2
    - lines_out:
      - L1011
      sources_out:
      - S2
      min_fault_a: 937.14
      floor_a: 711.7
      blind: false
      sGroup: 2
    - lines_out:
      - L1011
      sources_out:
      - S1
      min_fault_a: 936.46
      floor_a: 488.22
      blind: false
      sGroup: 2
    - lines_out:
      - L1011
      sources_out:
      - S6
      min_fault_a: 906.73
      floor_a: 788.08
      blind: false
      sGroup: 2
    - lines_out:
      - L1011
      sources_out:
      - S3
      min_fault_a: 900.13
      floor_a: 776.28
      blind: false
      sGroup: 2
    - lines_out:
      - L78
      sources_out:
      - S6
      min_fault_a: 791.28
      floor_a: 195.0
      blind: false
      sGroup: 3
    - lines_out:
      - L56
      sources_out:
      - S8
      min_fault_a: 782.98
      floor_a: 244.44
      blind: false
      sGroup: 3
    - lines_out:
      - L56
      sources_out:
      - S6
      min_fault_a: 778.22
      floor_a: 368.22
      blind: false
      sGroup: 3
    - lines_out:
      - L25
      sources_out:
      - S6
      min_fault_a: 742.09
      floor_a: 243.93
      blind: false
      sGroup: 4
    - lines_out:
      - L47
      sources_out:
      - S6
      min_fault_a: 731.19
      floor_a: 205.39
      blind: false
      sGroup: 4
    - lines_out:
      - L25
      sources_out:
      - S8
      min_fault_a: 724.02
      floor_a: 123.02
      blind: false
      sGroup: 4
    - lines_out:
      - L79
      sources_out:
      - S6
      min_fault_a: 722.03
      floor_a: 166.09
      blind: false
      sGroup: 4
    - lines_out: []
      sources_out:
      - S6
      min_fault_a: 719.85
      floor_a: 501.96
      blind: false
      sGroup: 4
    - lines_out:
      - L612
      sources_out:
      - S6
      min_fault_a: 719.28
      floor_a: 293.53
      blind: false
      sGroup: 4
    - lines_out:
      - L23
      sources_out:
      - S6
      min_fault_a: 718.49
      floor_a: 229.87
      blind: false
      sGroup: 4
    - lines_out:
      - L1213
      sources_out:
      - S6
      min_fault_a: 717.92
      floor_a: 247.79
      blind: false
      sGroup: 4
    - lines_out:
      - L613
      sources_out:
      - S6
      min_fault_a: 715.46
      floor_a: 263.52
      blind: false
      sGroup: 4
    - lines_out:
      - L56
      sources_out: []
      min_fault_a: 710.07
      floor_a: 254.38
      blind: false
      sGroup: 4
    - lines_out:
      - L613
      sources_out:
      - S8
      min_fault_a: 699.54
      floor_a: 287.04
      blind: false
      sGroup: 4
    - lines_out:
      - L914
      sources_out:
      - S6
      min_fault_a: 697.87
      floor_a: 354.93
      blind: false
      sGroup: 4
    - lines_out:
      - L1314
      sources_out:
      - S6
      min_fault_a: 697.08
      floor_a: 268.27
      blind: false
      sGroup: 4
    - lines_out:
      - L78
      sources_out: []
      min_fault_a: 696.95
      floor_a: 81.45
      blind: false
      sGroup: 4
    - lines_out:
      - L78
      sources_out:
      - S8
      min_fault_a: 696.95
      floor_a: 94.86
      blind: false
      sGroup: 4
    - lines_out: []
      sources_out:
      - S8
      min_fault_a: 696.95
      floor_a: 451.8
      blind: false
      sGroup: 4
    - lines_out:
      - L23
      sources_out:
      - S8
      min_fault_a: 696.23
      floor_a: 123.31
      blind: false
      sGroup: 4
    - lines_out:
      - L612
      sources_out:
      - S8
      min_fault_a: 695.34
      floor_a: 268.65
      blind: false
      sGroup: 4
    - lines_out:
      - L1213
      sources_out:
      - S8
      min_fault_a: 694.8
      floor_a: 294.2
      blind: false
      sGroup: 4
    - lines_out:
      - L45
      sources_out:
      - S6
      min_fault_a: 676.89
      floor_a: 219.94
      blind: false
      sGroup: 4
    - lines_out:
      - L1314
      sources_out:
      - S8
      min_fault_a: 676.54
      floor_a: 228.32
      blind: false
      sGroup: 4
    - lines_out:
      - L56
      sources_out:
      - S2
      min_fault_a: 675.88
      floor_a: 239.46
      blind: false
      sGroup: 4
    - lines_out:
      - L914
      sources_out:
      - S8
      min_fault_a: 675.47
      floor_a: 253.18
      blind: false
      sGroup: 4
    - lines_out:
      - L47
      sources_out: []
      min_fault_a: 673.48
      floor_a: 153.87
      blind: false
      sGroup: 4
    - lines_out:
      - L78
      sources_out:
      - S2
      min_fault_a: 669.47
      floor_a: 73.77
      blind: false
      sGroup: 4
    - lines_out:
      - L25
      sources_out:
      - S1
      min_fault_a: 668.42
      floor_a: 108.15
      blind: false
      sGroup: 4
    - lines_out:
      - L23
      sources_out:
      - S1
      min_fault_a: 667.36
      floor_a: 103.75
      blind: false
      sGroup: 4
    - lines_out:
      - L25
      sources_out: []
      min_fault_a: 666.26
      floor_a: 122.69
      blind: false
      sGroup: 4
    - lines_out:
      - L12
      sources_out:
      - S1
      min_fault_a: 665.97
      floor_a: 101.34
      blind: false
      sGroup: 4
    - lines_out:
      - L15
      sources_out:
      - S1
      min_fault_a: 665.96
      floor_a: 101.34
      blind: false
      sGroup: 4
    - lines_out: []
      sources_out:
      - S1
      min_fault_a: 664.72
      floor_a: 355.96
      blind: false
      sGroup: 5
    - lines_out:
      - L56
      sources_out:
      - S1
      min_fault_a: 664.33
      floor_a: 133.54
      blind: false
      sGroup: 5
    - lines_out:
      - L12
      sources_out:
      - S6
      min_fault_a: 663.14
      floor_a: 215.98
      blind: false
      sGroup: 5
    - lines_out:
      - L47
      sources_out:
      - S1
      min_fault_a: 662.9
      floor_a: 98.11
      blind: false
      sGroup: 5
    - lines_out:
      - L12
      sources_out:
      - S8
      min_fault_a: 661.48
      floor_a: 62.06
      blind: false
      sGroup: 5
    - lines_out:
      - L34
      sources_out:
      - S6
      min_fault_a: 659.12
      floor_a: 206.45
      blind: false
      sGroup: 5
    - lines_out:
      - L1213
      sources_out:
      - S1
      min_fault_a: 656.81
      floor_a: 207.82
      blind: false
      sGroup: 5
    - lines_out:
      - L612
      sources_out:
      - S1
      min_fault_a: 656.76
      floor_a: 174.95
      blind: false
      sGroup: 5
    - lines_out:
      - L12
      sources_out: []
      min_fault_a: 653.96
      floor_a: 99.52
      blind: false
      sGroup: 5
    - lines_out:
      - L45
      sources_out:
      - S1
      min_fault_a: 653.91
      floor_a: 100.02
      blind: false
      sGroup: 5
    - lines_out:
      - L47
      sources_out:
      - S2
      min_fault_a: 653.68
      floor_a: 148.5
      blind: false
      sGroup: 5
    - lines_out:
      - L49
      sources_out:
      - S6
      min_fault_a: 653.07
      floor_a: 198.52
      blind: false
      sGroup: 5
    - lines_out:
      - L45
      sources_out:
      - S8
      min_fault_a: 652.25
      floor_a: 86.05
      blind: false
      sGroup: 5
    - lines_out:
      - L613
      sources_out:
      - S1
      min_fault_a: 651.44
      floor_a: 188.68
      blind: false
      sGroup: 5
    - lines_out:
      - L23
      sources_out: []
      min_fault_a: 650.47
      floor_a: 131.54
      blind: false
      sGroup: 5
    - lines_out:
      - L24
      sources_out:
      - S6
      min_fault_a: 649.97
      floor_a: 204.54
      blind: false
      sGroup: 5
    - lines_out: []
      sources_out: []
      min_fault_a: 645.63
      floor_a: 440.0
      blind: false
      sGroup: 5
    - lines_out:
      - L15
      sources_out: []
      min_fault_a: 643.56
      floor_a: 130.28
      blind: false
      sGroup: 5
    - lines_out:
      - L15
      sources_out:
      - S6
      min_fault_a: 643.4
      floor_a: 245.34
      blind: false
      sGroup: 5
    - lines_out:
      - L1213
      sources_out: []
      min_fault_a: 643.22
      floor_a: 286.28
      blind: false
      sGroup: 5
    - lines_out:
      - L612
      sources_out: []
      min_fault_a: 641.29
      floor_a: 258.17
      blind: false
      sGroup: 5
    - lines_out:
      - L613
      sources_out: []
      min_fault_a: 641.17
      floor_a: 275.39
      blind: false
      sGroup: 5
    - lines_out:
      - L23
      sources_out:
      - S2
      min_fault_a: 640.77
      floor_a: 118.57
      blind: false
      sGroup: 5
    - lines_out:
      - L45
      sources_out: []
      min_fault_a: 640.76
      floor_a: 97.39
      blind: false
      sGroup: 5
    - lines_out:
      - L24
      sources_out:
      - S1
      min_fault_a: 637.15
      floor_a: 87.41
      blind: false
      sGroup: 5
    - lines_out:
      - L47
      sources_out:
      - S3
      min_fault_a: 636.29
      floor_a: 160.77
      blind: false
      sGroup: 5
    - lines_out:
      - L15
      sources_out:
      - S8
      min_fault_a: 634.96
      floor_a: 116.13
      blind: false
      sGroup: 5
    - lines_out:
      - L24
      sources_out:
      - S8
      min_fault_a: 632.2
      floor_a: 110.74
      blind: false
      sGroup: 5
    - lines_out:
      - L34
      sources_out:
      - S8
      min_fault_a: 631.75
      floor_a: 163.79
      blind: false
      sGroup: 5
    - lines_out:
      - L34
      sources_out:
      - S1
      min_fault_a: 631.26
      floor_a: 82.4
      blind: false
      sGroup: 5
    - lines_out:
      - L49
      sources_out:
      - S8
      min_fault_a: 631.06
      floor_a: 157.82
      blind: false
      sGroup: 5
    - lines_out:
      - L56
      sources_out:
      - S3
      min_fault_a: 629.74
      floor_a: 240.29
      blind: false
      sGroup: 5
    - lines_out:
      - L79
      sources_out: []
      min_fault_a: 629.65
      floor_a: 90.46
      blind: false
      sGroup: 5
    - lines_out:
      - L25
      sources_out:
      - S2
      min_fault_a: 628.67
      floor_a: 116.75
      blind: false
      sGroup: 5
    - lines_out: []
      sources_out:
      - S2
      min_fault_a: 627.44
      floor_a: 446.17
      blind: false
      sGroup: 5
    - lines_out:
      - L47
      sources_out:
      - S8
      min_fault_a: 623.36
      floor_a: 155.23
      blind: false
      sGroup: 5
    - lines_out:
      - L1213
      sources_out:
      - S2
      min_fault_a: 623.15
      floor_a: 300.35
      blind: false
      sGroup: 5
    - lines_out:
      - L15
      sources_out:
      - S2
      min_fault_a: 622.87
      floor_a: 126.36
      blind: false
      sGroup: 5
    - lines_out:
      - L24
      sources_out: []
      min_fault_a: 621.6
      floor_a: 113.43
      blind: false
      sGroup: 5
    - lines_out:
      - L612
      sources_out:
      - S2
      min_fault_a: 618.74
      floor_a: 269.48
      blind: false
      sGroup: 5
    - lines_out:
      - L12
      sources_out:
      - S2
      min_fault_a: 617.47
      floor_a: 70.71
      blind: false
      sGroup: 5
    - lines_out:
      - L45
      sources_out:
      - S2
      min_fault_a: 617.41
      floor_a: 96.82
      blind: false
      sGroup: 5
    - lines_out:
      - L34
      sources_out: []
      min_fault_a: 616.87
      floor_a: 172.67
      blind: false
      sGroup: 5
    - lines_out:
      - L613
      sources_out:
      - S2
      min_fault_a: 616.59
      floor_a: 291.18
      blind: false
      sGroup: 5
    - lines_out:
      - L25
      sources_out:
      - S3
      min_fault_a: 615.32
      floor_a: 147.82
      blind: false
      sGroup: 5
    - lines_out: []
      sources_out:
      - S3
      min_fault_a: 613.49
      floor_a: 493.33
      blind: false
      sGroup: 5
    - lines_out:
      - L24
      sources_out:
      - S2
      min_fault_a: 612.78
      floor_a: 114.34
      blind: false
      sGroup: 5
    - lines_out:
      - L79
      sources_out:
      - S2
      min_fault_a: 610.94
      floor_a: 89.45
      blind: false
      sGroup: 5
    - lines_out:
      - L1314
      sources_out: []
      min_fault_a: 608.84
      floor_a: 217.61
      blind: false
      sGroup: 5
    - lines_out:
      - L23
      sources_out:
      - S3
      min_fault_a: 605.31
      floor_a: 150.87
      blind: false
      sGroup: 5
    - lines_out:
      - L1213
      sources_out:
      - S3
      min_fault_a: 605.22
      floor_a: 308.19
      blind: false
      sGroup: 5
    - lines_out:
      - L612
      sources_out:
      - S3
      min_fault_a: 604.4
      floor_a: 293.01
      blind: false
      sGroup: 5
    - lines_out:
      - L914
      sources_out: []
      min_fault_a: 603.7
      floor_a: 248.82
      blind: false
      sGroup: 5
    - lines_out:
      - L15
      sources_out:
      - S3
      min_fault_a: 602.72
      floor_a: 123.63
      blind: false
      sGroup: 5
    - lines_out:
      - L613
      sources_out:
      - S3
      min_fault_a: 600.47
      floor_a: 305.6
      blind: false
      sGroup: 5
    - lines_out:
      - L34
      sources_out:
      - S2
      min_fault_a: 600.11
      floor_a: 172.64
      blind: false
      sGroup: 5
    - lines_out:
      - L49
      sources_out:
      - S1
      min_fault_a: 600.07
      floor_a: 103.38
      blind: false
      sGroup: 5
    - lines_out:
      - L12
      sources_out:
      - S3
      min_fault_a: 599.73
      floor_a: 67.85
      blind: false
      sGroup: 5
    - lines_out:
      - L34
      sources_out:
      - S3
      min_fault_a: 599.38
      floor_a: 179.5
      blind: false
      sGroup: 5
    - lines_out:
      - L78
      sources_out:
      - S3
      min_fault_a: 597.16
      floor_a: 59.0
      blind: false
      sGroup: 5
    - lines_out:
      - L45
      sources_out:
      - S3
      min_fault_a: 591.9
      floor_a: 96.18
      blind: false
      sGroup: 5
    - lines_out:
      - L79
      sources_out:
      - S1
      min_fault_a: 589.48
      floor_a: 73.95
      blind: false
      sGroup: 5
    - lines_out:
      - L79
      sources_out:
      - S8
      min_fault_a: 587.42
      floor_a: 88.92
      blind: false
      sGroup: 5
    - lines_out:
      - L24
      sources_out:
      - S3
      min_fault_a: 586.89
      floor_a: 134.36
      blind: false
      sGroup: 5
    - lines_out:
      - L49
      sources_out: []
      min_fault_a: 582.17
      floor_a: 154.97
      blind: false
      sGroup: 5
    - lines_out:
      - L1314
      sources_out:
      - S1
      min_fault_a: 582.15
      floor_a: 186.37
      blind: false
      sGroup: 5
    - lines_out:
      - L1314
      sources_out:
      - S2
      min_fault_a: 578.86
      floor_a: 230.97
      blind: false
      sGroup: 5
    - lines_out:
      - L79
      sources_out:
      - S3
      min_fault_a: 578.25
      floor_a: 85.38
      blind: false
      sGroup: 5
    - lines_out:
      - L78
      sources_out:
      - S1
      min_fault_a: 577.51
      floor_a: 50.05
      blind: false
      sGroup: 5
    - lines_out:
      - L914
      sources_out:
      - S2
      min_fault_a: 575.01
      floor_a: 262.59
      blind: false
      sGroup: 5
    - lines_out:
      - L914
      sources_out:
      - S1
      min_fault_a: 571.55
      floor_a: 149.83
      blind: false
      sGroup: 5
    - lines_out:
      - L49
      sources_out:
      - S2
      min_fault_a: 571.34
      floor_a: 155.43
      blind: false
      sGroup: 5
    - lines_out:
      - L49
      sources_out:
      - S3
      min_fault_a: 557.25
      floor_a: 159.42
      blind: false
      sGroup: 5
    - lines_out:
      - L1314
      sources_out:
      - S3
      min_fault_a: 526.93
      floor_a: 229.92
      blind: false
      sGroup: 6
    - lines_out:
      - L914
      sources_out:
      - S3
      min_fault_a: 516.58
      floor_a: 253.24
      blind: false
      sGroup: 6
  R914:
    relay: R914
    width_a: 105.0
    groups:
    - sGroup: 1
      lower_a: 951.19
      upper_a: 1056.19
      StrVal: 688.79
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 2
      lower_a: 846.19
      upper_a: 951.19
      StrVal: 752.01
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 3
      lower_a: 741.19
      upper_a: 846.19
      StrVal: 491.79
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 4
      lower_a: 636.19
      upper_a: 741.19
      StrVal: 515.22
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 5
      lower_a: 531.19
      upper_a: 636.19
      StrVal: 500.82
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 6
      lower_a: 426.19
      upper_a: 531.19
      StrVal: 283.1
      TmMult: 0.025
      curve: standard inverse/IEC
    selection:
    - lines_out:
      - L1314
      sources_out:
      - S8
      min_fault_a: 1056.19
      floor_a: 688.79
      blind: false
      sGroup: 1
    - lines_out:
      - L1314
      sources_out: []
      min_fault_a: 970.62
      floor_a: 670.9
      blind: false
      sGroup: 1
    - lines_out:
      - L1314
      sources_out:
      - S2
      min_fault_a: 927.98
      floor_a: 676.45
      blind: false
      sGroup: 2
    - lines_out:
      - L1314
      sources_out:
      - S1
      min_fault_a: 925.92
      floor_a: 461.53
      blind: false
      sGroup: 2
    - lines_out:
      - L1314
      sources_out:
      - S6
      min_fault_a: 894.84
      floor_a: 752.01
      blind: false
      sGroup: 2
    - lines_out:
      - L1314
      sources_out:
      - S3
      min_fault_a: 889.16
      floor_a: 741.9
      blind: false
      sGroup: 2
    - lines_out:
      - L56
      sources_out:
      - S6
      min_fault_a: 777.79
      floor_a: 368.77
      blind: false
      sGroup: 3
    - lines_out:
      - L613
      sources_out:
      - S8
      min_fault_a: 769.81
      floor_a: 442.32
      blind: false
      sGroup: 3
    - lines_out:
      - L613
      sources_out:
      - S6
      min_fault_a: 766.87
      floor_a: 491.79
      blind: false
      sGroup: 3
    - lines_out:
      - L78
      sources_out:
      - S6
      min_fault_a: 765.74
      floor_a: 173.69
      blind: false
      sGroup: 3
    - lines_out:
      - L56
      sources_out:
      - S8
      min_fault_a: 762.99
      floor_a: 248.64
      blind: false
      sGroup: 3
    - lines_out:
      - L25
      sources_out:
      - S6
      min_fault_a: 721.77
      floor_a: 228.21
      blind: false
      sGroup: 4
    - lines_out:
      - L612
      sources_out:
      - S6
      min_fault_a: 720.14
      floor_a: 421.78
      blind: false
      sGroup: 4
    - lines_out:
      - L613
      sources_out:
      - S1
      min_fault_a: 717.87
      floor_a: 285.26
      blind: false
      sGroup: 4
    - lines_out:
      - L1213
      sources_out:
      - S6
      min_fault_a: 715.91
      floor_a: 515.22
      blind: false
      sGroup: 4
    - lines_out:
      - L47
      sources_out:
      - S6
      min_fault_a: 713.23
      floor_a: 184.98
      blind: false
      sGroup: 4
    - lines_out:
      - L612
      sources_out:
      - S8
      min_fault_a: 708.19
      floor_a: 380.06
      blind: false
      sGroup: 4
    - lines_out:
      - L613
      sources_out: []
      min_fault_a: 706.07
      floor_a: 431.55
      blind: false
      sGroup: 4
    - lines_out:
      - L25
      sources_out:
      - S8
      min_fault_a: 698.0
      floor_a: 113.04
      blind: false
      sGroup: 4
    - lines_out: []
      sources_out:
      - S6
      min_fault_a: 697.66
      floor_a: 513.14
      blind: false
      sGroup: 4
    - lines_out:
      - L23
      sources_out:
      - S6
      min_fault_a: 696.71
      floor_a: 212.28
      blind: false
      sGroup: 4
    - lines_out:
      - L79
      sources_out:
      - S6
      min_fault_a: 696.13
      floor_a: 141.14
      blind: false
      sGroup: 4
    - lines_out:
      - L1213
      sources_out:
      - S8
      min_fault_a: 693.56
      floor_a: 460.29
      blind: false
      sGroup: 4
    - lines_out:
      - L611
      sources_out:
      - S6
      min_fault_a: 690.9
      floor_a: 265.9
      blind: false
      sGroup: 4
    - lines_out:
      - L56
      sources_out: []
      min_fault_a: 690.25
      floor_a: 260.31
      blind: false
      sGroup: 4
    - lines_out:
      - L1011
      sources_out:
      - S6
      min_fault_a: 689.18
      floor_a: 247.23
      blind: false
      sGroup: 4
    - lines_out:
      - L910
      sources_out:
      - S6
      min_fault_a: 688.23
      floor_a: 353.83
      blind: false
      sGroup: 4
    - lines_out:
      - L613
      sources_out:
      - S2
      min_fault_a: 682.24
      floor_a: 436.8
      blind: false
      sGroup: 4
    - lines_out:
      - L612
      sources_out:
      - S1
      min_fault_a: 671.1
      floor_a: 247.74
      blind: false
      sGroup: 4
    - lines_out:
      - L78
      sources_out: []
      min_fault_a: 668.83
      floor_a: 65.87
      blind: false
      sGroup: 4
    - lines_out:
      - L78
      sources_out:
      - S8
      min_fault_a: 668.83
      floor_a: 79.09
      blind: false
      sGroup: 4
    - lines_out: []
      sources_out:
      - S8
      min_fault_a: 668.83
      floor_a: 457.7
      blind: false
      sGroup: 4
    - lines_out:
      - L23
      sources_out:
      - S8
      min_fault_a: 668.23
      floor_a: 110.5
      blind: false
      sGroup: 4
    - lines_out:
      - L613
      sources_out:
      - S3
      min_fault_a: 664.9
      floor_a: 483.16
      blind: false
      sGroup: 4
    - lines_out:
      - L611
      sources_out:
      - S8
      min_fault_a: 659.83
      floor_a: 261.51
      blind: false
      sGroup: 4
    - lines_out:
      - L1011
      sources_out:
      - S8
      min_fault_a: 658.13
      floor_a: 187.8
      blind: false
      sGroup: 4
    - lines_out:
      - L45
      sources_out:
      - S6
      min_fault_a: 655.15
      floor_a: 201.2
      blind: false
      sGroup: 4
    - lines_out:
      - L910
      sources_out:
      - S8
      min_fault_a: 655.08
      floor_a: 244.96
      blind: false
      sGroup: 4
    - lines_out:
      - L47
      sources_out: []
      min_fault_a: 654.19
      floor_a: 133.4
      blind: false
      sGroup: 4
    - lines_out:
      - L56
      sources_out:
      - S2
      min_fault_a: 653.6
      floor_a: 242.26
      blind: false
      sGroup: 4
    - lines_out:
      - L612
      sources_out: []
      min_fault_a: 653.42
      floor_a: 368.96
      blind: false
      sGroup: 4
    - lines_out:
      - L1213
      sources_out:
      - S1
      min_fault_a: 653.15
      floor_a: 310.23
      blind: false
      sGroup: 4
    - lines_out:
      - L25
      sources_out: []
      min_fault_a: 643.83
      floor_a: 113.45
      blind: false
      sGroup: 4
    - lines_out:
      - L78
      sources_out:
      - S2
      min_fault_a: 642.58
      floor_a: 57.33
      blind: false
      sGroup: 4
    - lines_out:
      - L56
      sources_out:
      - S1
      min_fault_a: 641.8
      floor_a: 153.86
      blind: false
      sGroup: 4
    - lines_out:
      - L25
      sources_out:
      - S1
      min_fault_a: 640.64
      floor_a: 72.84
      blind: false
      sGroup: 4
    - lines_out:
      - L23
      sources_out:
      - S1
      min_fault_a: 639.25
      floor_a: 67.88
      blind: false
      sGroup: 4
    - lines_out:
      - L34
      sources_out:
      - S6
      min_fault_a: 638.77
      floor_a: 186.27
      blind: false
      sGroup: 4
    - lines_out:
      - L12
      sources_out:
      - S6
      min_fault_a: 638.42
      floor_a: 197.15
      blind: false
      sGroup: 4
    - lines_out:
      - L1213
      sources_out: []
      min_fault_a: 638.22
      floor_a: 450.08
      blind: false
      sGroup: 4
    - lines_out:
      - L47
      sources_out:
      - S1
      min_fault_a: 638.15
      floor_a: 104.75
      blind: false
      sGroup: 4
    - lines_out:
      - L12
      sources_out:
      - S1
      min_fault_a: 637.71
      floor_a: 65.15
      blind: false
      sGroup: 4
    - lines_out:
      - L15
      sources_out:
      - S1
      min_fault_a: 637.7
      floor_a: 65.15
      blind: false
      sGroup: 4
    - lines_out: []
      sources_out:
      - S1
      min_fault_a: 636.2
      floor_a: 371.48
      blind: false
      sGroup: 4
    - lines_out:
      - L612
      sources_out:
      - S2
      min_fault_a: 634.66
      floor_a: 377.98
      blind: false
      sGroup: 5
    - lines_out:
      - L12
      sources_out:
      - S8
      min_fault_a: 632.11
      floor_a: 56.83
      blind: false
      sGroup: 5
    - lines_out:
      - L15
      sources_out:
      - S6
      min_fault_a: 631.98
      floor_a: 230.87
      blind: false
      sGroup: 5
    - lines_out:
      - L47
      sources_out:
      - S2
      min_fault_a: 631.95
      floor_a: 128.66
      blind: false
      sGroup: 5
    - lines_out:
      - L45
      sources_out:
      - S1
      min_fault_a: 629.97
      floor_a: 63.65
      blind: false
      sGroup: 5
    - lines_out:
      - L12
      sources_out: []
      min_fault_a: 629.73
      floor_a: 66.43
      blind: false
      sGroup: 5
    - lines_out:
      - L24
      sources_out:
      - S6
      min_fault_a: 628.89
      floor_a: 184.13
      blind: false
      sGroup: 5
    - lines_out:
      - L23
      sources_out: []
      min_fault_a: 628.25
      floor_a: 118.36
      blind: false
      sGroup: 5
    - lines_out:
      - L45
      sources_out:
      - S8
      min_fault_a: 627.66
      floor_a: 63.26
      blind: false
      sGroup: 5
    - lines_out:
      - L49
      sources_out:
      - S6
      min_fault_a: 626.42
      floor_a: 177.32
      blind: false
      sGroup: 5
    - lines_out: []
      sources_out: []
      min_fault_a: 623.02
      floor_a: 448.22
      blind: false
      sGroup: 5
    - lines_out:
      - L15
      sources_out: []
      min_fault_a: 621.02
      floor_a: 116.92
      blind: false
      sGroup: 5
    - lines_out:
      - L1213
      sources_out:
      - S2
      min_fault_a: 619.34
      floor_a: 455.22
      blind: false
      sGroup: 5
    - lines_out:
      - L612
      sources_out:
      - S3
      min_fault_a: 618.82
      floor_a: 415.95
      blind: false
      sGroup: 5
    - lines_out:
      - L45
      sources_out: []
      min_fault_a: 617.4
      floor_a: 66.16
      blind: false
      sGroup: 5
    - lines_out:
      - L23
      sources_out:
      - S2
      min_fault_a: 615.81
      floor_a: 107.09
      blind: false
      sGroup: 5
    - lines_out:
      - L47
      sources_out:
      - S3
      min_fault_a: 614.68
      floor_a: 142.92
      blind: false
      sGroup: 5
    - lines_out:
      - L24
      sources_out:
      - S1
      min_fault_a: 612.42
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L79
      sources_out: []
      min_fault_a: 608.6
      floor_a: 87.73
      blind: false
      sGroup: 5
    - lines_out:
      - L56
      sources_out:
      - S3
      min_fault_a: 606.66
      floor_a: 255.03
      blind: false
      sGroup: 5
    - lines_out:
      - L34
      sources_out:
      - S1
      min_fault_a: 606.41
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L1213
      sources_out:
      - S3
      min_fault_a: 604.94
      floor_a: 500.82
      blind: false
      sGroup: 5
    - lines_out:
      - L25
      sources_out:
      - S2
      min_fault_a: 604.14
      floor_a: 106.47
      blind: false
      sGroup: 5
    - lines_out: []
      sources_out:
      - S2
      min_fault_a: 602.72
      floor_a: 452.32
      blind: false
      sGroup: 5
    - lines_out:
      - L15
      sources_out:
      - S8
      min_fault_a: 602.51
      floor_a: 106.36
      blind: false
      sGroup: 5
    - lines_out:
      - L24
      sources_out:
      - S8
      min_fault_a: 602.19
      floor_a: 100.52
      blind: false
      sGroup: 5
    - lines_out:
      - L34
      sources_out:
      - S8
      min_fault_a: 602.09
      floor_a: 152.27
      blind: false
      sGroup: 5
    - lines_out:
      - L49
      sources_out:
      - S8
      min_fault_a: 601.89
      floor_a: 133.6
      blind: false
      sGroup: 5
    - lines_out:
      - L47
      sources_out:
      - S8
      min_fault_a: 599.39
      floor_a: 135.67
      blind: false
      sGroup: 5
    - lines_out:
      - L15
      sources_out:
      - S2
      min_fault_a: 598.97
      floor_a: 113.41
      blind: false
      sGroup: 5
    - lines_out:
      - L24
      sources_out: []
      min_fault_a: 598.76
      floor_a: 103.36
      blind: false
      sGroup: 5
    - lines_out:
      - L611
      sources_out: []
      min_fault_a: 597.21
      floor_a: 250.37
      blind: false
      sGroup: 5
    - lines_out:
      - L34
      sources_out: []
      min_fault_a: 593.73
      floor_a: 161.16
      blind: false
      sGroup: 5
    - lines_out:
      - L1011
      sources_out: []
      min_fault_a: 593.51
      floor_a: 181.42
      blind: false
      sGroup: 5
    - lines_out:
      - L45
      sources_out:
      - S2
      min_fault_a: 593.3
      floor_a: 75.58
      blind: false
      sGroup: 5
    - lines_out:
      - L12
      sources_out:
      - S2
      min_fault_a: 592.48
      floor_a: 57.01
      blind: false
      sGroup: 5
    - lines_out:
      - L25
      sources_out:
      - S3
      min_fault_a: 590.14
      floor_a: 140.88
      blind: false
      sGroup: 5
    - lines_out:
      - L79
      sources_out:
      - S2
      min_fault_a: 589.16
      floor_a: 90.01
      blind: false
      sGroup: 5
    - lines_out: []
      sources_out:
      - S3
      min_fault_a: 587.97
      floor_a: 497.16
      blind: false
      sGroup: 5
    - lines_out:
      - L910
      sources_out: []
      min_fault_a: 585.97
      floor_a: 240.53
      blind: false
      sGroup: 5
    - lines_out:
      - L24
      sources_out:
      - S2
      min_fault_a: 584.88
      floor_a: 104.93
      blind: false
      sGroup: 5
    - lines_out:
      - L611
      sources_out:
      - S1
      min_fault_a: 582.48
      floor_a: 180.33
      blind: false
      sGroup: 5
    - lines_out:
      - L15
      sources_out:
      - S3
      min_fault_a: 580.06
      floor_a: 111.16
      blind: false
      sGroup: 5
    - lines_out:
      - L1011
      sources_out:
      - S1
      min_fault_a: 577.86
      floor_a: 165.8
      blind: false
      sGroup: 5
    - lines_out:
      - L23
      sources_out:
      - S3
      min_fault_a: 575.77
      floor_a: 141.04
      blind: false
      sGroup: 5
    - lines_out:
      - L34
      sources_out:
      - S2
      min_fault_a: 575.36
      floor_a: 160.42
      blind: false
      sGroup: 5
    - lines_out:
      - L34
      sources_out:
      - S3
      min_fault_a: 574.46
      floor_a: 168.62
      blind: false
      sGroup: 5
    - lines_out:
      - L12
      sources_out:
      - S3
      min_fault_a: 572.1
      floor_a: 52.2
      blind: false
      sGroup: 5
    - lines_out:
      - L49
      sources_out:
      - S1
      min_fault_a: 571.39
      floor_a: 98.59
      blind: false
      sGroup: 5
    - lines_out:
      - L611
      sources_out:
      - S2
      min_fault_a: 568.68
      floor_a: 264.3
      blind: false
      sGroup: 5
    - lines_out:
      - L78
      sources_out:
      - S3
      min_fault_a: 567.97
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L45
      sources_out:
      - S3
      min_fault_a: 566.39
      floor_a: 77.53
      blind: false
      sGroup: 5
    - lines_out:
      - L1011
      sources_out:
      - S2
      min_fault_a: 565.15
      floor_a: 199.32
      blind: false
      sGroup: 5
    - lines_out:
      - L910
      sources_out:
      - S1
      min_fault_a: 564.79
      floor_a: 150.32
      blind: false
      sGroup: 5
    - lines_out:
      - L79
      sources_out:
      - S1
      min_fault_a: 564.47
      floor_a: 51.14
      blind: false
      sGroup: 5
    - lines_out:
      - L79
      sources_out:
      - S8
      min_fault_a: 563.88
      floor_a: 88.78
      blind: false
      sGroup: 5
    - lines_out:
      - L24
      sources_out:
      - S3
      min_fault_a: 561.24
      floor_a: 125.57
      blind: false
      sGroup: 5
    - lines_out:
      - L910
      sources_out:
      - S2
      min_fault_a: 559.19
      floor_a: 254.19
      blind: false
      sGroup: 5
    - lines_out:
      - L49
      sources_out: []
      min_fault_a: 556.61
      floor_a: 136.15
      blind: false
      sGroup: 5
    - lines_out:
      - L79
      sources_out:
      - S3
      min_fault_a: 554.57
      floor_a: 88.51
      blind: false
      sGroup: 5
    - lines_out:
      - L78
      sources_out:
      - S1
      min_fault_a: 549.48
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L49
      sources_out:
      - S2
      min_fault_a: 542.93
      floor_a: 130.92
      blind: false
      sGroup: 5
    - lines_out:
      - L49
      sources_out:
      - S3
      min_fault_a: 530.74
      floor_a: 140.74
      blind: false
      sGroup: 6
    - lines_out:
      - L611
      sources_out:
      - S3
      min_fault_a: 522.57
      floor_a: 283.1
      blind: false
      sGroup: 6
    - lines_out:
      - L1011
      sources_out:
      - S3
      min_fault_a: 522.19
      floor_a: 188.52
      blind: false
      sGroup: 6
    - lines_out:
      - L910
      sources_out:
      - S3
      min_fault_a: 508.65
      floor_a: 243.16
      blind: false
      sGroup: 6
  R94:
    relay: R94
    width_a: 45.0
    groups:
    - sGroup: 1
      lower_a: 405.78
      upper_a: 450.78
      StrVal: 202.89
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 2
      lower_a: 315.78
      upper_a: 360.78
      StrVal: 157.89
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 3
      lower_a: 270.78
      upper_a: 315.78
      StrVal: 135.39
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 4
      lower_a: 225.78
      upper_a: 270.78
      StrVal: 124.9
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 5
      lower_a: 180.78
      upper_a: 225.78
      StrVal: 139.46
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 6
      lower_a: 135.78
      upper_a: 180.78
      StrVal: 78.15
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 7
      lower_a: 90.78
      upper_a: 135.78
      StrVal: 50.0
      TmMult: 0.025
      curve: standard inverse/IEC
    selection:
    - lines_out:
      - L47
      sources_out:
      - S3
      min_fault_a: 450.78
      floor_a: 50.0
      blind: false
      sGroup: 1
    - lines_out:
      - L47
      sources_out:
      - S2
      min_fault_a: 443.72
      floor_a: 50.0
      blind: false
      sGroup: 1
    - lines_out:
      - L47
      sources_out: []
      min_fault_a: 436.58
      floor_a: 50.0
      blind: false
      sGroup: 1
    - lines_out:
      - L47
      sources_out:
      - S1
      min_fault_a: 418.51
      floor_a: 67.49
      blind: false
      sGroup: 1
    - lines_out:
      - L47
      sources_out:
      - S8
      min_fault_a: 332.99
      floor_a: 50.0
      blind: false
      sGroup: 2
    - lines_out:
      - L79
      sources_out:
      - S3
      min_fault_a: 280.4
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out:
      - L79
      sources_out:
      - S8
      min_fault_a: 280.34
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out:
      - L79
      sources_out:
      - S2
      min_fault_a: 270.81
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out:
      - L47
      sources_out:
      - S6
      min_fault_a: 266.75
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L79
      sources_out: []
      min_fault_a: 266.36
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L45
      sources_out:
      - S3
      min_fault_a: 254.42
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L79
      sources_out:
      - S1
      min_fault_a: 252.38
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L56
      sources_out:
      - S3
      min_fault_a: 250.51
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L56
      sources_out:
      - S2
      min_fault_a: 250.0
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L56
      sources_out: []
      min_fault_a: 249.43
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L56
      sources_out:
      - S1
      min_fault_a: 249.11
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L45
      sources_out:
      - S2
      min_fault_a: 242.68
      floor_a: 50.22
      blind: false
      sGroup: 4
    - lines_out:
      - L24
      sources_out:
      - S3
      min_fault_a: 240.42
      floor_a: 79.72
      blind: false
      sGroup: 4
    - lines_out:
      - L45
      sources_out: []
      min_fault_a: 238.26
      floor_a: 58.45
      blind: false
      sGroup: 4
    - lines_out:
      - L45
      sources_out:
      - S1
      min_fault_a: 237.68
      floor_a: 105.37
      blind: false
      sGroup: 4
    - lines_out:
      - L23
      sources_out:
      - S3
      min_fault_a: 236.13
      floor_a: 50.04
      blind: false
      sGroup: 4
    - lines_out:
      - L12
      sources_out:
      - S3
      min_fault_a: 234.08
      floor_a: 82.72
      blind: false
      sGroup: 4
    - lines_out:
      - L34
      sources_out:
      - S3
      min_fault_a: 231.77
      floor_a: 62.09
      blind: false
      sGroup: 4
    - lines_out: []
      sources_out:
      - S3
      min_fault_a: 230.88
      floor_a: 120.04
      blind: false
      sGroup: 4
    - lines_out:
      - L34
      sources_out:
      - S2
      min_fault_a: 229.7
      floor_a: 52.16
      blind: false
      sGroup: 4
    - lines_out:
      - L24
      sources_out: []
      min_fault_a: 229.61
      floor_a: 83.75
      blind: false
      sGroup: 4
    - lines_out:
      - L24
      sources_out:
      - S1
      min_fault_a: 229.54
      floor_a: 124.9
      blind: false
      sGroup: 4
    - lines_out:
      - L24
      sources_out:
      - S2
      min_fault_a: 229.42
      floor_a: 90.99
      blind: false
      sGroup: 4
    - lines_out:
      - L25
      sources_out:
      - S3
      min_fault_a: 228.72
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L34
      sources_out: []
      min_fault_a: 228.3
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L612
      sources_out:
      - S3
      min_fault_a: 228.09
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L1213
      sources_out:
      - S3
      min_fault_a: 227.81
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L45
      sources_out:
      - S8
      min_fault_a: 226.7
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L34
      sources_out:
      - S1
      min_fault_a: 225.34
      floor_a: 139.46
      blind: false
      sGroup: 5
    - lines_out:
      - L12
      sources_out:
      - S2
      min_fault_a: 224.78
      floor_a: 117.48
      blind: false
      sGroup: 5
    - lines_out:
      - L613
      sources_out:
      - S3
      min_fault_a: 224.41
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out: []
      sources_out:
      - S2
      min_fault_a: 223.3
      floor_a: 134.15
      blind: false
      sGroup: 5
    - lines_out:
      - L25
      sources_out:
      - S2
      min_fault_a: 223.06
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out: []
      sources_out: []
      min_fault_a: 222.02
      floor_a: 132.72
      blind: false
      sGroup: 5
    - lines_out:
      - L56
      sources_out:
      - S8
      min_fault_a: 221.36
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L612
      sources_out:
      - S2
      min_fault_a: 221.23
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L1213
      sources_out:
      - S2
      min_fault_a: 220.47
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L12
      sources_out: []
      min_fault_a: 219.83
      floor_a: 111.7
      blind: false
      sGroup: 5
    - lines_out:
      - L612
      sources_out: []
      min_fault_a: 219.33
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L1213
      sources_out: []
      min_fault_a: 219.15
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out: []
      sources_out:
      - S1
      min_fault_a: 219.12
      floor_a: 128.76
      blind: false
      sGroup: 5
    - lines_out:
      - L23
      sources_out: []
      min_fault_a: 218.94
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L23
      sources_out:
      - S2
      min_fault_a: 218.92
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L613
      sources_out:
      - S2
      min_fault_a: 217.94
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L15
      sources_out:
      - S3
      min_fault_a: 217.32
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L12
      sources_out:
      - S1
      min_fault_a: 216.82
      floor_a: 89.18
      blind: false
      sGroup: 5
    - lines_out:
      - L15
      sources_out:
      - S1
      min_fault_a: 216.82
      floor_a: 64.43
      blind: false
      sGroup: 5
    - lines_out:
      - L612
      sources_out:
      - S1
      min_fault_a: 216.49
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L1213
      sources_out:
      - S1
      min_fault_a: 216.07
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L23
      sources_out:
      - S1
      min_fault_a: 216.07
      floor_a: 107.23
      blind: false
      sGroup: 5
    - lines_out:
      - L25
      sources_out: []
      min_fault_a: 216.07
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L613
      sources_out: []
      min_fault_a: 216.07
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L15
      sources_out: []
      min_fault_a: 215.68
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L24
      sources_out:
      - S8
      min_fault_a: 215.02
      floor_a: 72.86
      blind: false
      sGroup: 5
    - lines_out:
      - L78
      sources_out:
      - S3
      min_fault_a: 213.61
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L613
      sources_out:
      - S1
      min_fault_a: 212.99
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L34
      sources_out:
      - S8
      min_fault_a: 212.81
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L25
      sources_out:
      - S1
      min_fault_a: 212.66
      floor_a: 81.39
      blind: false
      sGroup: 5
    - lines_out:
      - L15
      sources_out:
      - S2
      min_fault_a: 211.23
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L78
      sources_out:
      - S2
      min_fault_a: 206.69
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L78
      sources_out: []
      min_fault_a: 204.9
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L78
      sources_out:
      - S8
      min_fault_a: 204.9
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out: []
      sources_out:
      - S8
      min_fault_a: 204.9
      floor_a: 99.69
      blind: false
      sGroup: 5
    - lines_out:
      - L12
      sources_out:
      - S8
      min_fault_a: 204.68
      floor_a: 82.7
      blind: false
      sGroup: 5
    - lines_out:
      - L612
      sources_out:
      - S8
      min_fault_a: 202.73
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L23
      sources_out:
      - S8
      min_fault_a: 202.68
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L1213
      sources_out:
      - S8
      min_fault_a: 201.91
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L611
      sources_out:
      - S3
      min_fault_a: 201.34
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L25
      sources_out:
      - S8
      min_fault_a: 198.66
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L613
      sources_out:
      - S8
      min_fault_a: 198.6
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L1011
      sources_out:
      - S3
      min_fault_a: 198.39
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L611
      sources_out:
      - S2
      min_fault_a: 195.79
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L15
      sources_out:
      - S8
      min_fault_a: 194.81
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L611
      sources_out: []
      min_fault_a: 194.15
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L78
      sources_out:
      - S1
      min_fault_a: 193.66
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L1011
      sources_out:
      - S2
      min_fault_a: 193.36
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L1314
      sources_out:
      - S3
      min_fault_a: 193.33
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L910
      sources_out:
      - S3
      min_fault_a: 191.62
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L611
      sources_out:
      - S1
      min_fault_a: 191.44
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L1011
      sources_out: []
      min_fault_a: 191.19
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L1314
      sources_out:
      - S2
      min_fault_a: 188.6
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L914
      sources_out:
      - S3
      min_fault_a: 187.66
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L1011
      sources_out:
      - S1
      min_fault_a: 187.51
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L1314
      sources_out: []
      min_fault_a: 186.44
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L910
      sources_out:
      - S2
      min_fault_a: 186.36
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L910
      sources_out: []
      min_fault_a: 185.79
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L914
      sources_out:
      - S2
      min_fault_a: 183.38
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L1314
      sources_out:
      - S1
      min_fault_a: 182.41
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L910
      sources_out:
      - S1
      min_fault_a: 182.35
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L914
      sources_out: []
      min_fault_a: 182.35
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L914
      sources_out:
      - S1
      min_fault_a: 178.5
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L611
      sources_out:
      - S8
      min_fault_a: 175.34
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L1011
      sources_out:
      - S8
      min_fault_a: 173.01
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L1314
      sources_out:
      - S8
      min_fault_a: 167.38
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L910
      sources_out:
      - S8
      min_fault_a: 166.78
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L914
      sources_out:
      - S8
      min_fault_a: 163.02
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L45
      sources_out:
      - S6
      min_fault_a: 155.57
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L24
      sources_out:
      - S6
      min_fault_a: 142.15
      floor_a: 78.15
      blind: false
      sGroup: 6
    - lines_out:
      - L34
      sources_out:
      - S6
      min_fault_a: 139.15
      floor_a: 64.67
      blind: false
      sGroup: 6
    - lines_out:
      - L79
      sources_out:
      - S6
      min_fault_a: 134.0
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out: []
      sources_out:
      - S6
      min_fault_a: 127.96
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L1213
      sources_out:
      - S6
      min_fault_a: 127.1
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L612
      sources_out:
      - S6
      min_fault_a: 126.95
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L12
      sources_out:
      - S6
      min_fault_a: 126.63
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L23
      sources_out:
      - S6
      min_fault_a: 126.62
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L613
      sources_out:
      - S6
      min_fault_a: 124.5
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L25
      sources_out:
      - S6
      min_fault_a: 124.49
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L910
      sources_out:
      - S6
      min_fault_a: 118.28
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L1011
      sources_out:
      - S6
      min_fault_a: 118.12
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L914
      sources_out:
      - S6
      min_fault_a: 116.14
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L1314
      sources_out:
      - S6
      min_fault_a: 116.11
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L611
      sources_out:
      - S6
      min_fault_a: 115.52
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L78
      sources_out:
      - S6
      min_fault_a: 112.46
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L15
      sources_out:
      - S6
      min_fault_a: 100.21
      floor_a: 50.0
      blind: false
      sGroup: 7
    - lines_out:
      - L56
      sources_out:
      - S6
      min_fault_a: 63.56
      floor_a: 50.0
      blind: true
      sGroup: 7
  R97:
    relay: R97
    width_a: 80.0
    groups:
    - sGroup: 1
      lower_a: 730.87
      upper_a: 810.87
      StrVal: 393.03
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 2
      lower_a: 650.87
      upper_a: 730.87
      StrVal: 390.91
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 3
      lower_a: 490.87
      upper_a: 570.87
      StrVal: 245.44
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 4
      lower_a: 410.87
      upper_a: 490.87
      StrVal: 221.77
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 5
      lower_a: 330.87
      upper_a: 410.87
      StrVal: 165.44
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 6
      lower_a: 250.87
      upper_a: 330.87
      StrVal: 125.44
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 7
      lower_a: 170.87
      upper_a: 250.87
      StrVal: 85.44
      TmMult: 0.025
      curve: standard inverse/IEC
    selection:
    - lines_out:
      - L47
      sources_out:
      - S8
      min_fault_a: 810.87
      floor_a: 389.35
      blind: false
      sGroup: 1
    - lines_out:
      - L47
      sources_out:
      - S6
      min_fault_a: 779.18
      floor_a: 393.03
      blind: false
      sGroup: 1
    - lines_out:
      - L47
      sources_out: []
      min_fault_a: 716.15
      floor_a: 365.57
      blind: false
      sGroup: 2
    - lines_out:
      - L47
      sources_out:
      - S1
      min_fault_a: 702.18
      floor_a: 309.29
      blind: false
      sGroup: 2
    - lines_out:
      - L47
      sources_out:
      - S2
      min_fault_a: 689.22
      floor_a: 379.4
      blind: false
      sGroup: 2
    - lines_out:
      - L47
      sources_out:
      - S3
      min_fault_a: 673.48
      floor_a: 390.91
      blind: false
      sGroup: 2
    - lines_out:
      - L56
      sources_out:
      - S8
      min_fault_a: 520.2
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out:
      - L45
      sources_out:
      - S8
      min_fault_a: 518.33
      floor_a: 77.59
      blind: false
      sGroup: 3
    - lines_out:
      - L613
      sources_out:
      - S8
      min_fault_a: 513.88
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out:
      - L78
      sources_out: []
      min_fault_a: 510.32
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out:
      - L78
      sources_out:
      - S8
      min_fault_a: 510.32
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out: []
      sources_out:
      - S8
      min_fault_a: 510.32
      floor_a: 167.79
      blind: false
      sGroup: 3
    - lines_out:
      - L612
      sources_out:
      - S8
      min_fault_a: 509.52
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out:
      - L23
      sources_out:
      - S8
      min_fault_a: 508.1
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out:
      - L1213
      sources_out:
      - S8
      min_fault_a: 507.08
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out:
      - L12
      sources_out:
      - S8
      min_fault_a: 506.91
      floor_a: 67.15
      blind: false
      sGroup: 3
    - lines_out:
      - L78
      sources_out:
      - S3
      min_fault_a: 501.87
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out:
      - L56
      sources_out: []
      min_fault_a: 500.28
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out:
      - L25
      sources_out:
      - S8
      min_fault_a: 499.02
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out:
      - L78
      sources_out:
      - S2
      min_fault_a: 498.77
      floor_a: 50.0
      blind: false
      sGroup: 3
    - lines_out:
      - L24
      sources_out:
      - S8
      min_fault_a: 495.05
      floor_a: 119.42
      blind: false
      sGroup: 3
    - lines_out:
      - L56
      sources_out:
      - S1
      min_fault_a: 490.13
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L611
      sources_out:
      - S8
      min_fault_a: 489.84
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L34
      sources_out:
      - S8
      min_fault_a: 489.14
      floor_a: 81.66
      blind: false
      sGroup: 4
    - lines_out:
      - L56
      sources_out:
      - S2
      min_fault_a: 488.66
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L15
      sources_out:
      - S8
      min_fault_a: 487.98
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L45
      sources_out:
      - S1
      min_fault_a: 483.71
      floor_a: 88.86
      blind: false
      sGroup: 4
    - lines_out:
      - L45
      sources_out: []
      min_fault_a: 478.06
      floor_a: 95.25
      blind: false
      sGroup: 4
    - lines_out:
      - L613
      sources_out: []
      min_fault_a: 477.84
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L1011
      sources_out:
      - S8
      min_fault_a: 477.34
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L612
      sources_out: []
      min_fault_a: 475.49
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L45
      sources_out:
      - S3
      min_fault_a: 474.23
      floor_a: 74.88
      blind: false
      sGroup: 4
    - lines_out:
      - L56
      sources_out:
      - S3
      min_fault_a: 473.98
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out: []
      sources_out: []
      min_fault_a: 473.19
      floor_a: 197.07
      blind: false
      sGroup: 4
    - lines_out:
      - L1213
      sources_out: []
      min_fault_a: 473.09
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L78
      sources_out:
      - S1
      min_fault_a: 471.61
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out: []
      sources_out:
      - S1
      min_fault_a: 471.19
      floor_a: 163.86
      blind: false
      sGroup: 4
    - lines_out:
      - L613
      sources_out:
      - S1
      min_fault_a: 471.11
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L612
      sources_out:
      - S1
      min_fault_a: 470.29
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L23
      sources_out: []
      min_fault_a: 470.17
      floor_a: 58.24
      blind: false
      sGroup: 4
    - lines_out:
      - L12
      sources_out: []
      min_fault_a: 469.35
      floor_a: 92.94
      blind: false
      sGroup: 4
    - lines_out:
      - L1314
      sources_out:
      - S8
      min_fault_a: 468.89
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L23
      sources_out:
      - S3
      min_fault_a: 467.43
      floor_a: 83.63
      blind: false
      sGroup: 4
    - lines_out:
      - L45
      sources_out:
      - S2
      min_fault_a: 467.16
      floor_a: 77.51
      blind: false
      sGroup: 4
    - lines_out:
      - L1213
      sources_out:
      - S1
      min_fault_a: 466.87
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L23
      sources_out:
      - S1
      min_fault_a: 466.37
      floor_a: 107.72
      blind: false
      sGroup: 4
    - lines_out:
      - L613
      sources_out:
      - S2
      min_fault_a: 466.1
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L12
      sources_out:
      - S1
      min_fault_a: 466.07
      floor_a: 68.09
      blind: false
      sGroup: 4
    - lines_out:
      - L15
      sources_out:
      - S1
      min_fault_a: 466.07
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L613
      sources_out:
      - S3
      min_fault_a: 464.06
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out: []
      sources_out:
      - S3
      min_fault_a: 463.65
      floor_a: 220.73
      blind: false
      sGroup: 4
    - lines_out: []
      sources_out:
      - S2
      min_fault_a: 463.51
      floor_a: 221.77
      blind: false
      sGroup: 4
    - lines_out:
      - L612
      sources_out:
      - S2
      min_fault_a: 462.51
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L612
      sources_out:
      - S3
      min_fault_a: 462.21
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L25
      sources_out: []
      min_fault_a: 462.06
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L25
      sources_out:
      - S2
      min_fault_a: 461.93
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L25
      sources_out:
      - S1
      min_fault_a: 460.82
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L24
      sources_out:
      - S1
      min_fault_a: 460.36
      floor_a: 129.5
      blind: false
      sGroup: 4
    - lines_out:
      - L23
      sources_out:
      - S2
      min_fault_a: 460.19
      floor_a: 60.26
      blind: false
      sGroup: 4
    - lines_out:
      - L15
      sources_out: []
      min_fault_a: 459.91
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L1213
      sources_out:
      - S2
      min_fault_a: 459.87
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L1213
      sources_out:
      - S3
      min_fault_a: 459.35
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L25
      sources_out:
      - S3
      min_fault_a: 457.05
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L611
      sources_out: []
      min_fault_a: 456.13
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L49
      sources_out:
      - S8
      min_fault_a: 455.79
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L12
      sources_out:
      - S3
      min_fault_a: 455.34
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L24
      sources_out: []
      min_fault_a: 454.54
      floor_a: 126.44
      blind: false
      sGroup: 4
    - lines_out:
      - L12
      sources_out:
      - S2
      min_fault_a: 454.53
      floor_a: 102.41
      blind: false
      sGroup: 4
    - lines_out:
      - L910
      sources_out:
      - S8
      min_fault_a: 452.63
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L24
      sources_out:
      - S3
      min_fault_a: 451.7
      floor_a: 118.55
      blind: false
      sGroup: 4
    - lines_out:
      - L24
      sources_out:
      - S2
      min_fault_a: 451.05
      floor_a: 128.97
      blind: false
      sGroup: 4
    - lines_out:
      - L34
      sources_out: []
      min_fault_a: 450.14
      floor_a: 98.04
      blind: false
      sGroup: 4
    - lines_out:
      - L914
      sources_out:
      - S8
      min_fault_a: 449.85
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L34
      sources_out:
      - S3
      min_fault_a: 449.81
      floor_a: 104.87
      blind: false
      sGroup: 4
    - lines_out:
      - L34
      sources_out:
      - S1
      min_fault_a: 447.7
      floor_a: 152.64
      blind: false
      sGroup: 4
    - lines_out:
      - L34
      sources_out:
      - S2
      min_fault_a: 443.1
      floor_a: 94.14
      blind: false
      sGroup: 4
    - lines_out:
      - L1011
      sources_out: []
      min_fault_a: 443.02
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L49
      sources_out:
      - S3
      min_fault_a: 441.69
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L611
      sources_out:
      - S2
      min_fault_a: 440.8
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L15
      sources_out:
      - S2
      min_fault_a: 438.56
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L611
      sources_out:
      - S3
      min_fault_a: 436.27
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L611
      sources_out:
      - S1
      min_fault_a: 436.05
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L1314
      sources_out: []
      min_fault_a: 435.59
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L15
      sources_out:
      - S3
      min_fault_a: 434.44
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L49
      sources_out:
      - S1
      min_fault_a: 430.69
      floor_a: 151.91
      blind: false
      sGroup: 4
    - lines_out:
      - L1011
      sources_out:
      - S2
      min_fault_a: 427.3
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L49
      sources_out: []
      min_fault_a: 426.87
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L49
      sources_out:
      - S2
      min_fault_a: 426.68
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L910
      sources_out: []
      min_fault_a: 420.33
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L1314
      sources_out:
      - S2
      min_fault_a: 420.1
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L1011
      sources_out:
      - S1
      min_fault_a: 419.08
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L914
      sources_out: []
      min_fault_a: 417.74
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L34
      sources_out:
      - S6
      min_fault_a: 416.68
      floor_a: 101.31
      blind: false
      sGroup: 4
    - lines_out:
      - L1011
      sources_out:
      - S3
      min_fault_a: 416.37
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L78
      sources_out:
      - S6
      min_fault_a: 416.29
      floor_a: 50.0
      blind: false
      sGroup: 4
    - lines_out:
      - L1314
      sources_out:
      - S3
      min_fault_a: 408.02
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L1314
      sources_out:
      - S1
      min_fault_a: 407.68
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L910
      sources_out:
      - S2
      min_fault_a: 401.81
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L914
      sources_out:
      - S2
      min_fault_a: 401.07
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L910
      sources_out:
      - S3
      min_fault_a: 390.08
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L914
      sources_out:
      - S3
      min_fault_a: 389.7
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L45
      sources_out:
      - S6
      min_fault_a: 388.89
      floor_a: 76.54
      blind: false
      sGroup: 5
    - lines_out:
      - L24
      sources_out:
      - S6
      min_fault_a: 385.43
      floor_a: 118.77
      blind: false
      sGroup: 5
    - lines_out:
      - L910
      sources_out:
      - S1
      min_fault_a: 384.31
      floor_a: 98.87
      blind: false
      sGroup: 5
    - lines_out:
      - L914
      sources_out:
      - S1
      min_fault_a: 381.56
      floor_a: 83.74
      blind: false
      sGroup: 5
    - lines_out:
      - L23
      sources_out:
      - S6
      min_fault_a: 381.2
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L25
      sources_out:
      - S6
      min_fault_a: 380.6
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out: []
      sources_out:
      - S6
      min_fault_a: 380.0
      floor_a: 96.37
      blind: false
      sGroup: 5
    - lines_out:
      - L612
      sources_out:
      - S6
      min_fault_a: 378.02
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L1213
      sources_out:
      - S6
      min_fault_a: 376.96
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L613
      sources_out:
      - S6
      min_fault_a: 371.83
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L12
      sources_out:
      - S6
      min_fault_a: 352.17
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L611
      sources_out:
      - S6
      min_fault_a: 352.0
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L1011
      sources_out:
      - S6
      min_fault_a: 343.85
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L1314
      sources_out:
      - S6
      min_fault_a: 336.17
      floor_a: 50.0
      blind: false
      sGroup: 5
    - lines_out:
      - L910
      sources_out:
      - S6
      min_fault_a: 330.16
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L914
      sources_out:
      - S6
      min_fault_a: 324.71
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L15
      sources_out:
      - S6
      min_fault_a: 278.62
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L49
      sources_out:
      - S6
      min_fault_a: 278.01
      floor_a: 50.0
      blind: false
      sGroup: 6
    - lines_out:
      - L56
      sources_out:
      - S6
      min_fault_a: 227.55
      floor_a: 50.0
      blind: false
      sGroup: 7
