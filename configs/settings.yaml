# Setting groups and selection maps per relay, written by `ied settings derive`
# from the grid model; the sGroup values stand in the SCD as well.
relays:
  R1011:
    relay: R1011
    width_a: 90.0
    groups:
    - sGroup: 1
      lower_a: 816.1978482144967
      upper_a: 906.1978482144967
      StrVal: 408.09892410724837
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 2
      lower_a: 546.1978482144967
      upper_a: 636.1978482144967
      StrVal: 273.09892410724837
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 3
      lower_a: 456.19784821449673
      upper_a: 546.1978482144967
      StrVal: 228.09892410724837
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 4
      lower_a: 366.19784821449673
      upper_a: 456.19784821449673
      StrVal: 205.22033460935697
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 5
      lower_a: 276.19784821449673
      upper_a: 366.19784821449673
      StrVal: 205.22033460935697
      TmMult: 0.025
      curve: standard inverse/IEC
    selection:
    - lines_out:
      - L611
      sources_out:
      - S1
      min_fault_a: 906.1978482144967
      sGroup: 1
    - lines_out:
      - L611
      sources_out: []
      min_fault_a: 899.9098980348131
      sGroup: 1
    - lines_out:
      - L611
      sources_out:
      - S2
      min_fault_a: 885.1650833264222
      sGroup: 1
    - lines_out:
      - L611
      sources_out:
      - S3
      min_fault_a: 872.5135843726842
      sGroup: 1
    - lines_out:
      - L611
      sources_out:
      - S8
      min_fault_a: 856.6170995614904
      sGroup: 1
    - lines_out:
      - L611
      sources_out:
      - S6
      min_fault_a: 845.145753030775
      sGroup: 1
    - lines_out:
      - L914
      sources_out:
      - S6
      min_fault_a: 570.7285479436908
      sGroup: 2
    - lines_out:
      - L1314
      sources_out:
      - S6
      min_fault_a: 558.8640878177358
      sGroup: 2
    - lines_out:
      - L56
      sources_out:
      - S6
      min_fault_a: 547.5743545888939
      sGroup: 2
    - lines_out:
      - L78
      sources_out:
      - S6
      min_fault_a: 518.541159537009
      sGroup: 3
    - lines_out:
      - L914
      sources_out:
      - S8
      min_fault_a: 505.3670613597862
      sGroup: 3
    - lines_out:
      - L1314
      sources_out:
      - S8
      min_fault_a: 497.54341273797155
      sGroup: 3
    - lines_out:
      - L613
      sources_out:
      - S6
      min_fault_a: 491.5394276066394
      sGroup: 3
    - lines_out:
      - L56
      sources_out:
      - S8
      min_fault_a: 490.4420619803136
      sGroup: 3
    - lines_out:
      - L25
      sources_out:
      - S6
      min_fault_a: 489.3213320096815
      sGroup: 3
    - lines_out:
      - L914
      sources_out:
      - S1
      min_fault_a: 485.99179844259874
      sGroup: 3
    - lines_out:
      - L914
      sources_out: []
      min_fault_a: 484.5788692045426
      sGroup: 3
    - lines_out:
      - L1213
      sources_out:
      - S6
      min_fault_a: 481.78078582346615
      sGroup: 3
    - lines_out:
      - L612
      sources_out:
      - S6
      min_fault_a: 481.05318836518956
      sGroup: 3
    - lines_out:
      - L23
      sources_out:
      - S6
      min_fault_a: 478.8704778720024
      sGroup: 3
    - lines_out:
      - L1314
      sources_out: []
      min_fault_a: 477.8295860250824
      sGroup: 3
    - lines_out:
      - L47
      sources_out:
      - S6
      min_fault_a: 477.3115442766392
      sGroup: 3
    - lines_out: []
      sources_out:
      - S6
      min_fault_a: 476.0243850833537
      sGroup: 3
    - lines_out:
      - L1314
      sources_out:
      - S1
      min_fault_a: 474.4183089794866
      sGroup: 3
    - lines_out:
      - L79
      sources_out:
      - S6
      min_fault_a: 470.43200173068544
      sGroup: 3
    - lines_out:
      - L45
      sources_out:
      - S6
      min_fault_a: 462.81893582589873
      sGroup: 3
    - lines_out:
      - L56
      sources_out:
      - S1
      min_fault_a: 452.93072071274275
      sGroup: 4
    - lines_out:
      - L914
      sources_out:
      - S2
      min_fault_a: 450.46041513256586
      sGroup: 4
    - lines_out:
      - L56
      sources_out: []
      min_fault_a: 447.40763117952145
      sGroup: 4
    - lines_out:
      - L12
      sources_out:
      - S6
      min_fault_a: 445.85951366730865
      sGroup: 4
    - lines_out:
      - L613
      sources_out:
      - S8
      min_fault_a: 444.25557340083265
      sGroup: 4
    - lines_out:
      - L15
      sources_out:
      - S6
      min_fault_a: 444.15629244932626
      sGroup: 4
    - lines_out:
      - L1314
      sources_out:
      - S2
      min_fault_a: 444.1111947639451
      sGroup: 4
    - lines_out:
      - L613
      sources_out:
      - S1
      min_fault_a: 442.34299396949746
      sGroup: 4
    - lines_out:
      - L25
      sources_out:
      - S8
      min_fault_a: 440.8515201207935
      sGroup: 4
    - lines_out:
      - L45
      sources_out:
      - S1
      min_fault_a: 439.1933586333765
      sGroup: 4
    - lines_out:
      - L613
      sources_out: []
      min_fault_a: 436.2736041153646
      sGroup: 4
    - lines_out:
      - L47
      sources_out: []
      min_fault_a: 435.5811672447398
      sGroup: 4
    - lines_out:
      - L25
      sources_out:
      - S1
      min_fault_a: 433.8850068606889
      sGroup: 4
    - lines_out:
      - L1213
      sources_out:
      - S1
      min_fault_a: 433.82816636989065
      sGroup: 4
    - lines_out:
      - L23
      sources_out:
      - S1
      min_fault_a: 433.43094998909515
      sGroup: 4
    - lines_out:
      - L1213
      sources_out:
      - S8
      min_fault_a: 432.67997838015896
      sGroup: 4
    - lines_out:
      - L45
      sources_out: []
      min_fault_a: 432.2483423021851
      sGroup: 4
    - lines_out:
      - L914
      sources_out:
      - S3
      min_fault_a: 432.1809958302689
      sGroup: 4
    - lines_out:
      - L12
      sources_out:
      - S1
      min_fault_a: 431.82314807632685
      sGroup: 4
    - lines_out:
      - L15
      sources_out:
      - S1
      min_fault_a: 431.81986933322855
      sGroup: 4
    - lines_out:
      - L24
      sources_out:
      - S6
      min_fault_a: 430.86252113813396
      sGroup: 4
    - lines_out: []
      sources_out:
      - S1
      min_fault_a: 430.78388417483603
      sGroup: 4
    - lines_out:
      - L612
      sources_out:
      - S8
      min_fault_a: 430.1386659933084
      sGroup: 4
    - lines_out:
      - L612
      sources_out:
      - S1
      min_fault_a: 430.0401389129015
      sGroup: 4
    - lines_out:
      - L34
      sources_out:
      - S6
      min_fault_a: 429.4546295243284
      sGroup: 4
    - lines_out:
      - L12
      sources_out: []
      min_fault_a: 429.3753986605175
      sGroup: 4
    - lines_out:
      - L56
      sources_out:
      - S2
      min_fault_a: 429.21639764196976
      sGroup: 4
    - lines_out:
      - L23
      sources_out: []
      min_fault_a: 428.6666031480743
      sGroup: 4
    - lines_out:
      - L25
      sources_out: []
      min_fault_a: 427.9548917799567
      sGroup: 4
    - lines_out:
      - L1213
      sources_out: []
      min_fault_a: 427.3418297551383
      sGroup: 4
    - lines_out:
      - L23
      sources_out:
      - S8
      min_fault_a: 426.79395777435127
      sGroup: 4
    - lines_out: []
      sources_out:
      - S8
      min_fault_a: 426.13431288149104
      sGroup: 4
    - lines_out:
      - L78
      sources_out: []
      min_fault_a: 426.1342961280013
      sGroup: 4
    - lines_out:
      - L78
      sources_out:
      - S8
      min_fault_a: 426.13429612799956
      sGroup: 4
    - lines_out:
      - L47
      sources_out:
      - S1
      min_fault_a: 425.706731233803
      sGroup: 4
    - lines_out:
      - L1314
      sources_out:
      - S3
      min_fault_a: 425.63326737492025
      sGroup: 4
    - lines_out: []
      sources_out: []
      min_fault_a: 424.3527120055655
      sGroup: 4
    - lines_out:
      - L612
      sources_out: []
      min_fault_a: 422.7409110512864
      sGroup: 4
    - lines_out:
      - L47
      sources_out:
      - S2
      min_fault_a: 419.8213627131769
      sGroup: 4
    - lines_out:
      - L613
      sources_out:
      - S2
      min_fault_a: 418.6828065586306
      sGroup: 4
    - lines_out:
      - L15
      sources_out: []
      min_fault_a: 417.7524038558185
      sGroup: 4
    - lines_out:
      - L49
      sources_out:
      - S6
      min_fault_a: 417.7443506703803
      sGroup: 4
    - lines_out:
      - L56
      sources_out:
      - S3
      min_fault_a: 414.5140593332259
      sGroup: 4
    - lines_out:
      - L45
      sources_out:
      - S8
      min_fault_a: 413.1280130472594
      sGroup: 4
    - lines_out:
      - L24
      sources_out:
      - S1
      min_fault_a: 413.0718303359914
      sGroup: 4
    - lines_out:
      - L23
      sources_out:
      - S2
      min_fault_a: 412.657411204178
      sGroup: 4
    - lines_out:
      - L45
      sources_out:
      - S2
      min_fault_a: 412.1893310057448
      sGroup: 4
    - lines_out:
      - L1213
      sources_out:
      - S2
      min_fault_a: 410.60273264274974
      sGroup: 4
    - lines_out:
      - L25
      sources_out:
      - S2
      min_fault_a: 409.54799668879315
      sGroup: 4
    - lines_out: []
      sources_out:
      - S2
      min_fault_a: 408.0053449894655
      sGroup: 4
    - lines_out:
      - L612
      sources_out:
      - S2
      min_fault_a: 406.7812623105477
      sGroup: 4
    - lines_out:
      - L34
      sources_out:
      - S1
      min_fault_a: 406.36364611718267
      sGroup: 4
    - lines_out:
      - L24
      sources_out: []
      min_fault_a: 405.41857286508406
      sGroup: 4
    - lines_out:
      - L613
      sources_out:
      - S3
      min_fault_a: 405.38318360792596
      sGroup: 4
    - lines_out:
      - L12
      sources_out:
      - S8
      min_fault_a: 405.11699978798845
      sGroup: 4
    - lines_out:
      - L47
      sources_out:
      - S3
      min_fault_a: 404.8448060572506
      sGroup: 4
    - lines_out:
      - L78
      sources_out:
      - S2
      min_fault_a: 401.57457228425994
      sGroup: 4
    - lines_out:
      - L15
      sources_out:
      - S2
      min_fault_a: 400.7918094182565
      sGroup: 4
    - lines_out:
      - L34
      sources_out: []
      min_fault_a: 399.5266990484305
      sGroup: 4
    - lines_out:
      - L1213
      sources_out:
      - S3
      min_fault_a: 398.64064184500444
      sGroup: 4
    - lines_out:
      - L24
      sources_out:
      - S2
      min_fault_a: 397.4757154988435
      sGroup: 4
    - lines_out:
      - L12
      sources_out:
      - S2
      min_fault_a: 396.65587250197933
      sGroup: 4
    - lines_out: []
      sources_out:
      - S3
      min_fault_a: 396.4819891139983
      sGroup: 4
    - lines_out:
      - L25
      sources_out:
      - S3
      min_fault_a: 395.42477024071695
      sGroup: 4
    - lines_out:
      - L612
      sources_out:
      - S3
      min_fault_a: 394.83340836159596
      sGroup: 4
    - lines_out:
      - L79
      sources_out: []
      min_fault_a: 394.3824727176737
      sGroup: 4
    - lines_out:
      - L45
      sources_out:
      - S3
      min_fault_a: 390.86111209587335
      sGroup: 4
    - lines_out:
      - L15
      sources_out:
      - S3
      min_fault_a: 389.5150693731325
      sGroup: 4
    - lines_out:
      - L47
      sources_out:
      - S8
      min_fault_a: 389.0423291135361
      sGroup: 4
    - lines_out:
      - L49
      sources_out:
      - S1
      min_fault_a: 387.40979626000274
      sGroup: 4
    - lines_out:
      - L23
      sources_out:
      - S3
      min_fault_a: 386.7437963024532
      sGroup: 4
    - lines_out:
      - L15
      sources_out:
      - S8
      min_fault_a: 386.6933598878391
      sGroup: 4
    - lines_out:
      - L34
      sources_out:
      - S3
      min_fault_a: 385.8558119222034
      sGroup: 4
    - lines_out:
      - L34
      sources_out:
      - S2
      min_fault_a: 385.2372362972528
      sGroup: 4
    - lines_out:
      - L12
      sources_out:
      - S3
      min_fault_a: 384.0453139100861
      sGroup: 4
    - lines_out:
      - L79
      sources_out:
      - S2
      min_fault_a: 380.58894776271217
      sGroup: 4
    - lines_out:
      - L49
      sources_out: []
      min_fault_a: 379.56750146450963
      sGroup: 4
    - lines_out:
      - L24
      sources_out:
      - S8
      min_fault_a: 377.18134988209084
      sGroup: 4
    - lines_out:
      - L24
      sources_out:
      - S3
      min_fault_a: 375.3685052754439
      sGroup: 4
    - lines_out:
      - L49
      sources_out:
      - S8
      min_fault_a: 372.97639525926746
      sGroup: 4
    - lines_out:
      - L34
      sources_out:
      - S8
      min_fault_a: 369.9654198178228
      sGroup: 4
    - lines_out:
      - L79
      sources_out:
      - S1
      min_fault_a: 369.8428367461343
      sGroup: 4
    - lines_out:
      - L49
      sources_out:
      - S2
      min_fault_a: 367.0351934392226
      sGroup: 4
    - lines_out:
      - L79
      sources_out:
      - S8
      min_fault_a: 365.75694385961907
      sGroup: 5
    - lines_out:
      - L79
      sources_out:
      - S3
      min_fault_a: 361.67474421717355
      sGroup: 5
    - lines_out:
      - L78
      sources_out:
      - S3
      min_fault_a: 361.34614006646325
      sGroup: 5
    - lines_out:
      - L78
      sources_out:
      - S1
      min_fault_a: 359.97762643791776
      sGroup: 5
    - lines_out:
      - L49
      sources_out:
      - S3
      min_fault_a: 357.5949003663211
      sGroup: 5
  R109:
    relay: R109
    width_a: 40.0
    groups:
    - sGroup: 1
      lower_a: 398.6745439106834
      upper_a: 438.6745439106834
      StrVal: 368.2129977637235
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 2
      lower_a: 358.6745439106834
      upper_a: 398.6745439106834
      StrVal: 358.6745439106834
      TmMult: 0.025
      curve: standard inverse/IEC
    selection:
    - lines_out:
      - L1314
      sources_out:
      - S8
      min_fault_a: 438.6745439106834
      sGroup: 1
    - lines_out:
      - L1314
      sources_out:
      - S3
      min_fault_a: 432.3884116927667
      sGroup: 1
    - lines_out:
      - L1314
      sources_out:
      - S1
      min_fault_a: 423.95601855688096
      sGroup: 1
    - lines_out:
      - L1314
      sources_out:
      - S2
      min_fault_a: 419.4035035891439
      sGroup: 1
    - lines_out:
      - L1314
      sources_out: []
      min_fault_a: 419.04171806009765
      sGroup: 1
    - lines_out:
      - L914
      sources_out:
      - S8
      min_fault_a: 410.0380812950075
      sGroup: 1
    - lines_out:
      - L914
      sources_out:
      - S3
      min_fault_a: 403.18546163155264
      sGroup: 1
    - lines_out:
      - L914
      sources_out:
      - S1
      min_fault_a: 393.9418700471359
      sGroup: 2
    - lines_out:
      - L914
      sources_out: []
      min_fault_a: 390.30129394200065
      sGroup: 2
    - lines_out:
      - L914
      sources_out:
      - S2
      min_fault_a: 389.9879816052843
      sGroup: 2
  R1110:
    relay: R1110
    width_a: 75.0
    groups:
    - sGroup: 1
      lower_a: 685.3880023111078
      upper_a: 760.3880023111078
      StrVal: 342.6940011555539
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 2
      lower_a: 535.3880023111078
      upper_a: 610.3880023111078
      StrVal: 267.6940011555539
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 3
      lower_a: 460.3880023111078
      upper_a: 535.3880023111078
      StrVal: 230.1940011555539
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 4
      lower_a: 385.3880023111078
      upper_a: 460.3880023111078
      StrVal: 205.22033460935697
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 5
      lower_a: 310.3880023111078
      upper_a: 385.3880023111078
      StrVal: 205.22033460935697
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 6
      lower_a: 235.3880023111078
      upper_a: 310.3880023111078
      StrVal: 205.22033460935697
      TmMult: 0.025
      curve: standard inverse/IEC
    selection:
    - lines_out:
      - L910
      sources_out:
      - S6
      min_fault_a: 760.3880023111078
      sGroup: 1
    - lines_out:
      - L910
      sources_out: []
      min_fault_a: 597.0408741562728
      sGroup: 2
    - lines_out:
      - L910
      sources_out:
      - S1
      min_fault_a: 588.3599609701544
      sGroup: 2
    - lines_out:
      - L910
      sources_out:
      - S2
      min_fault_a: 583.8990822245248
      sGroup: 2
    - lines_out:
      - L910
      sources_out:
      - S8
      min_fault_a: 581.3518300864465
      sGroup: 2
    - lines_out:
      - L910
      sources_out:
      - S3
      min_fault_a: 580.4423397113203
      sGroup: 2
    - lines_out:
      - L1314
      sources_out:
      - S8
      min_fault_a: 523.5398985517793
      sGroup: 3
    - lines_out:
      - L1314
      sources_out:
      - S1
      min_fault_a: 518.0198808104435
      sGroup: 3
    - lines_out:
      - L1314
      sources_out:
      - S3
      min_fault_a: 515.5807093032316
      sGroup: 3
    - lines_out:
      - L1314
      sources_out: []
      min_fault_a: 504.28390411214775
      sGroup: 3
    - lines_out:
      - L1314
      sources_out:
      - S2
      min_fault_a: 504.08156709864295
      sGroup: 3
    - lines_out:
      - L914
      sources_out:
      - S8
      min_fault_a: 489.3518805343156
      sGroup: 3
    - lines_out:
      - L914
      sources_out:
      - S3
      min_fault_a: 485.30532063560577
      sGroup: 3
    - lines_out:
      - L914
      sources_out:
      - S1
      min_fault_a: 483.81814221474724
      sGroup: 3
    - lines_out:
      - L914
      sources_out:
      - S2
      min_fault_a: 473.5863646098187
      sGroup: 3
    - lines_out:
      - L613
      sources_out:
      - S1
      min_fault_a: 473.2061200197255
      sGroup: 3
    - lines_out:
      - L613
      sources_out:
      - S8
      min_fault_a: 471.35677640293267
      sGroup: 3
    - lines_out:
      - L914
      sources_out: []
      min_fault_a: 469.9526770950072
      sGroup: 3
    - lines_out:
      - L613
      sources_out:
      - S3
      min_fault_a: 467.9401806769047
      sGroup: 3
    - lines_out:
      - L79
      sources_out:
      - S6
      min_fault_a: 466.21012328164085
      sGroup: 3
    - lines_out:
      - L613
      sources_out: []
      min_fault_a: 461.57389972893236
      sGroup: 3
    - lines_out:
      - L613
      sources_out:
      - S2
      min_fault_a: 460.8939047333633
      sGroup: 3
    - lines_out:
      - L47
      sources_out:
      - S8
      min_fault_a: 454.53107783562945
      sGroup: 4
    - lines_out:
      - L79
      sources_out:
      - S1
      min_fault_a: 453.56911707717705
      sGroup: 4
    - lines_out:
      - L34
      sources_out:
      - S8
      min_fault_a: 451.9805126508154
      sGroup: 4
    - lines_out:
      - L34
      sources_out:
      - S1
      min_fault_a: 451.91400460508066
      sGroup: 4
    - lines_out:
      - L612
      sources_out:
      - S1
      min_fault_a: 451.5842095205191
      sGroup: 4
    - lines_out:
      - L24
      sources_out:
      - S8
      min_fault_a: 451.4839186012752
      sGroup: 4
    - lines_out:
      - L49
      sources_out:
      - S1
      min_fault_a: 451.43088063969964
      sGroup: 4
    - lines_out:
      - L24
      sources_out:
      - S1
      min_fault_a: 451.32348278518987
      sGroup: 4
    - lines_out:
      - L612
      sources_out:
      - S8
      min_fault_a: 450.98158574401515
      sGroup: 4
    - lines_out:
      - L49
      sources_out:
      - S8
      min_fault_a: 450.868308625343
      sGroup: 4
    - lines_out:
      - L78
      sources_out:
      - S3
      min_fault_a: 450.3926472239211
      sGroup: 4
    - lines_out:
      - L45
      sources_out:
      - S3
      min_fault_a: 450.29722412921774
      sGroup: 4
    - lines_out:
      - L1213
      sources_out:
      - S1
      min_fault_a: 450.13170417849506
      sGroup: 4
    - lines_out:
      - L45
      sources_out:
      - S8
      min_fault_a: 449.7672935162535
      sGroup: 4
    - lines_out:
      - L1213
      sources_out:
      - S8
      min_fault_a: 449.31695330988015
      sGroup: 4
    - lines_out:
      - L79
      sources_out:
      - S8
      min_fault_a: 448.10856348289985
      sGroup: 4
    - lines_out:
      - L612
      sources_out:
      - S3
      min_fault_a: 447.7847232688508
      sGroup: 4
    - lines_out:
      - L24
      sources_out:
      - S3
      min_fault_a: 447.5385884209387
      sGroup: 4
    - lines_out: []
      sources_out:
      - S1
      min_fault_a: 446.9333271460675
      sGroup: 4
    - lines_out:
      - L47
      sources_out:
      - S1
      min_fault_a: 446.8324240513662
      sGroup: 4
    - lines_out:
      - L23
      sources_out:
      - S3
      min_fault_a: 446.7837887791243
      sGroup: 4
    - lines_out:
      - L45
      sources_out:
      - S1
      min_fault_a: 446.73743778226793
      sGroup: 4
    - lines_out:
      - L78
      sources_out:
      - S2
      min_fault_a: 446.68345655942494
      sGroup: 4
    - lines_out:
      - L79
      sources_out:
      - S3
      min_fault_a: 446.63111519075676
      sGroup: 4
    - lines_out:
      - L1213
      sources_out:
      - S3
      min_fault_a: 446.1004594405788
      sGroup: 4
    - lines_out:
      - L12
      sources_out:
      - S8
      min_fault_a: 445.6827328424639
      sGroup: 4
    - lines_out:
      - L47
      sources_out:
      - S6
      min_fault_a: 445.6717945938314
      sGroup: 4
    - lines_out: []
      sources_out:
      - S8
      min_fault_a: 445.6427815185766
      sGroup: 4
    - lines_out:
      - L78
      sources_out: []
      min_fault_a: 445.6427775761493
      sGroup: 4
    - lines_out:
      - L78
      sources_out:
      - S8
      min_fault_a: 445.6427775761483
      sGroup: 4
    - lines_out:
      - L12
      sources_out:
      - S1
      min_fault_a: 444.72538573048627
      sGroup: 4
    - lines_out:
      - L15
      sources_out:
      - S1
      min_fault_a: 444.72183939226966
      sGroup: 4
    - lines_out:
      - L79
      sources_out:
      - S2
      min_fault_a: 444.1726277303124
      sGroup: 4
    - lines_out:
      - L79
      sources_out: []
      min_fault_a: 444.0168884383112
      sGroup: 4
    - lines_out:
      - L23
      sources_out:
      - S8
      min_fault_a: 443.61369511533445
      sGroup: 4
    - lines_out:
      - L23
      sources_out:
      - S1
      min_fault_a: 443.42417782079394
      sGroup: 4
    - lines_out:
      - L49
      sources_out:
      - S3
      min_fault_a: 442.57306001077745
      sGroup: 4
    - lines_out:
      - L612
      sources_out: []
      min_fault_a: 442.49612422859366
      sGroup: 4
    - lines_out: []
      sources_out:
      - S3
      min_fault_a: 442.47808301504335
      sGroup: 4
    - lines_out:
      - L56
      sources_out:
      - S1
      min_fault_a: 442.1403930590816
      sGroup: 4
    - lines_out:
      - L34
      sources_out:
      - S3
      min_fault_a: 441.7048091532124
      sGroup: 4
    - lines_out:
      - L612
      sources_out:
      - S2
      min_fault_a: 441.58130965494837
      sGroup: 4
    - lines_out:
      - L34
      sources_out:
      - S2
      min_fault_a: 441.45305815546175
      sGroup: 4
    - lines_out:
      - L12
      sources_out:
      - S3
      min_fault_a: 441.35369899753596
      sGroup: 4
    - lines_out:
      - L1213
      sources_out: []
      min_fault_a: 441.1503167529819
      sGroup: 4
    - lines_out:
      - L34
      sources_out: []
      min_fault_a: 441.0646392694408
      sGroup: 4
    - lines_out:
      - L25
      sources_out:
      - S1
      min_fault_a: 440.85290778222543
      sGroup: 4
    - lines_out:
      - L49
      sources_out:
      - S2
      min_fault_a: 440.00389927844316
      sGroup: 4
    - lines_out:
      - L1213
      sources_out:
      - S2
      min_fault_a: 439.92757322144973
      sGroup: 4
    - lines_out:
      - L49
      sources_out: []
      min_fault_a: 439.6757333030066
      sGroup: 4
    - lines_out:
      - L25
      sources_out:
      - S8
      min_fault_a: 439.36197503007946
      sGroup: 4
    - lines_out:
      - L25
      sources_out:
      - S3
      min_fault_a: 439.3270413240808
      sGroup: 4
    - lines_out:
      - L47
      sources_out:
      - S3
      min_fault_a: 439.0785873234889
      sGroup: 4
    - lines_out:
      - L24
      sources_out: []
      min_fault_a: 439.04891471019204
      sGroup: 4
    - lines_out:
      - L45
      sources_out:
      - S2
      min_fault_a: 438.60046855381165
      sGroup: 4
    - lines_out:
      - L24
      sources_out:
      - S2
      min_fault_a: 438.27662837971263
      sGroup: 4
    - lines_out:
      - L15
      sources_out:
      - S8
      min_fault_a: 438.0162783311132
      sGroup: 4
    - lines_out:
      - L12
      sources_out:
      - S2
      min_fault_a: 437.4684304908398
      sGroup: 4
    - lines_out:
      - L12
      sources_out: []
      min_fault_a: 437.4362205851889
      sGroup: 4
    - lines_out:
      - L45
      sources_out: []
      min_fault_a: 436.7443087158507
      sGroup: 4
    - lines_out: []
      sources_out:
      - S2
      min_fault_a: 436.70556446683355
      sGroup: 4
    - lines_out:
      - L56
      sources_out: []
      min_fault_a: 436.60906536275735
      sGroup: 4
    - lines_out: []
      sources_out: []
      min_fault_a: 435.77729138832285
      sGroup: 4
    - lines_out:
      - L25
      sources_out:
      - S2
      min_fault_a: 435.1044788201237
      sGroup: 4
    - lines_out:
      - L47
      sources_out: []
      min_fault_a: 434.9842491402003
      sGroup: 4
    - lines_out:
      - L47
      sources_out:
      - S2
      min_fault_a: 434.81516421235585
      sGroup: 4
    - lines_out:
      - L56
      sources_out:
      - S2
      min_fault_a: 434.7408173274968
      sGroup: 4
    - lines_out:
      - L15
      sources_out: []
      min_fault_a: 434.32483708738175
      sGroup: 4
    - lines_out:
      - L56
      sources_out:
      - S8
      min_fault_a: 434.0580147025574
      sGroup: 4
    - lines_out:
      - L56
      sources_out:
      - S3
      min_fault_a: 433.21838732847453
      sGroup: 4
    - lines_out:
      - L23
      sources_out:
      - S2
      min_fault_a: 433.1916420426063
      sGroup: 4
    - lines_out:
      - L23
      sources_out: []
      min_fault_a: 432.9849448156429
      sGroup: 4
    - lines_out:
      - L25
      sources_out: []
      min_fault_a: 429.7622914176478
      sGroup: 4
    - lines_out:
      - L15
      sources_out:
      - S2
      min_fault_a: 427.39745651007075
      sGroup: 4
    - lines_out:
      - L15
      sources_out:
      - S3
      min_fault_a: 427.069725575801
      sGroup: 4
    - lines_out:
      - L78
      sources_out:
      - S1
      min_fault_a: 424.6115641166732
      sGroup: 4
    - lines_out:
      - L78
      sources_out:
      - S6
      min_fault_a: 422.6981564737424
      sGroup: 4
    - lines_out:
      - L45
      sources_out:
      - S6
      min_fault_a: 415.66540566482286
      sGroup: 4
    - lines_out:
      - L1314
      sources_out:
      - S6
      min_fault_a: 410.853847192094
      sGroup: 4
    - lines_out:
      - L49
      sources_out:
      - S6
      min_fault_a: 410.3539113984637
      sGroup: 4
    - lines_out:
      - L24
      sources_out:
      - S6
      min_fault_a: 406.27058320761444
      sGroup: 4
    - lines_out:
      - L34
      sources_out:
      - S6
      min_fault_a: 400.45664327171846
      sGroup: 4
    - lines_out:
      - L914
      sources_out:
      - S6
      min_fault_a: 399.3455203608903
      sGroup: 4
    - lines_out:
      - L613
      sources_out:
      - S6
      min_fault_a: 398.3251582108276
      sGroup: 4
    - lines_out:
      - L612
      sources_out:
      - S6
      min_fault_a: 394.5531417166372
      sGroup: 4
    - lines_out:
      - L1213
      sources_out:
      - S6
      min_fault_a: 394.4212417832197
      sGroup: 4
    - lines_out: []
      sources_out:
      - S6
      min_fault_a: 392.8307760466459
      sGroup: 4
    - lines_out:
      - L23
      sources_out:
      - S6
      min_fault_a: 387.0707312296016
      sGroup: 4
    - lines_out:
      - L25
      sources_out:
      - S6
      min_fault_a: 382.6912630473358
      sGroup: 5
    - lines_out:
      - L12
      sources_out:
      - S6
      min_fault_a: 376.6571835945503
      sGroup: 5
    - lines_out:
      - L15
      sources_out:
      - S6
      min_fault_a: 309.6268741215997
      sGroup: 6
  R116:
    relay: R116
    width_a: 50.0
    groups:
    - sGroup: 1
      lower_a: 471.6376778092018
      upper_a: 521.6376778092018
      StrVal: 355.5926351555362
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 2
      lower_a: 421.6376778092018
      upper_a: 471.6376778092018
      StrVal: 355.5926351555362
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 3
      lower_a: 371.6376778092018
      upper_a: 421.6376778092018
      StrVal: 355.5926351555362
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 4
      lower_a: 321.6376778092018
      upper_a: 371.6376778092018
      StrVal: 321.6376778092018
      TmMult: 0.025
      curve: standard inverse/IEC
    selection:
    - lines_out:
      - L1314
      sources_out:
      - S6
      min_fault_a: 521.6376778092018
      sGroup: 1
    - lines_out:
      - L914
      sources_out:
      - S6
      min_fault_a: 520.8250645551312
      sGroup: 1
    - lines_out:
      - L1314
      sources_out: []
      min_fault_a: 426.71622270421017
      sGroup: 2
    - lines_out:
      - L914
      sources_out: []
      min_fault_a: 424.22954016318704
      sGroup: 2
    - lines_out:
      - L56
      sources_out:
      - S6
      min_fault_a: 379.10620178182194
      sGroup: 3
    - lines_out:
      - L1314
      sources_out:
      - S2
      min_fault_a: 374.62442652818487
      sGroup: 3
    - lines_out:
      - L914
      sources_out:
      - S8
      min_fault_a: 365.3477305990894
      sGroup: 4
    - lines_out:
      - L914
      sources_out:
      - S2
      min_fault_a: 363.38449106217706
      sGroup: 4
    - lines_out:
      - L914
      sources_out:
      - S1
      min_fault_a: 355.8157324796402
      sGroup: 4
  R12:
    relay: R12
    width_a: 115.0
    groups:
    - sGroup: 1
      lower_a: 1069.3042439642588
      upper_a: 1184.3042439642588
      StrVal: 534.6521219821294
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 2
      lower_a: 954.3042439642588
      upper_a: 1069.3042439642588
      StrVal: 477.1521219821294
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 3
      lower_a: 839.3042439642588
      upper_a: 954.3042439642588
      StrVal: 452.01674913967054
      TmMult: 0.025
      curve: standard inverse/IEC
    selection:
    - lines_out:
      - L15
      sources_out:
      - S6
      min_fault_a: 1184.3042439642588
      sGroup: 1
    - lines_out:
      - L15
      sources_out:
      - S3
      min_fault_a: 1140.7480239071149
      sGroup: 1
    - lines_out:
      - L15
      sources_out:
      - S2
      min_fault_a: 1098.0871050425949
      sGroup: 1
    - lines_out:
      - L78
      sources_out:
      - S3
      min_fault_a: 1061.194582992755
      sGroup: 2
    - lines_out:
      - L78
      sources_out:
      - S2
      min_fault_a: 1051.6745480341538
      sGroup: 2
    - lines_out:
      - L78
      sources_out:
      - S6
      min_fault_a: 1046.0007351233814
      sGroup: 2
    - lines_out:
      - L25
      sources_out:
      - S3
      min_fault_a: 1039.6002137251473
      sGroup: 2
    - lines_out:
      - L45
      sources_out:
      - S3
      min_fault_a: 1037.0819097103702
      sGroup: 2
    - lines_out:
      - L15
      sources_out:
      - S8
      min_fault_a: 1033.949458135657
      sGroup: 2
    - lines_out:
      - L34
      sources_out:
      - S3
      min_fault_a: 1032.301308245043
      sGroup: 2
    - lines_out:
      - L611
      sources_out:
      - S3
      min_fault_a: 1031.4106680046623
      sGroup: 2
    - lines_out:
      - L23
      sources_out:
      - S2
      min_fault_a: 1030.4611177811116
      sGroup: 2
    - lines_out:
      - L1314
      sources_out:
      - S3
      min_fault_a: 1029.779655670636
      sGroup: 2
    - lines_out:
      - L47
      sources_out:
      - S3
      min_fault_a: 1029.5538189982096
      sGroup: 2
    - lines_out:
      - L1011
      sources_out:
      - S3
      min_fault_a: 1028.9831437538899
      sGroup: 2
    - lines_out:
      - L23
      sources_out:
      - S6
      min_fault_a: 1028.4211334949937
      sGroup: 2
    - lines_out:
      - L25
      sources_out:
      - S2
      min_fault_a: 1027.215477612217
      sGroup: 2
    - lines_out:
      - L613
      sources_out:
      - S3
      min_fault_a: 1027.058813930329
      sGroup: 2
    - lines_out:
      - L612
      sources_out:
      - S3
      min_fault_a: 1025.7640136566938
      sGroup: 2
    - lines_out:
      - L914
      sources_out:
      - S3
      min_fault_a: 1025.6069847736333
      sGroup: 2
    - lines_out:
      - L1213
      sources_out:
      - S3
      min_fault_a: 1025.5267821209382
      sGroup: 2
    - lines_out: []
      sources_out:
      - S3
      min_fault_a: 1025.362978798501
      sGroup: 2
    - lines_out:
      - L49
      sources_out:
      - S3
      min_fault_a: 1024.5955718942676
      sGroup: 2
    - lines_out:
      - L56
      sources_out:
      - S6
      min_fault_a: 1024.4358486145109
      sGroup: 2
    - lines_out:
      - L910
      sources_out:
      - S3
      min_fault_a: 1024.2510344829047
      sGroup: 2
    - lines_out:
      - L45
      sources_out:
      - S6
      min_fault_a: 1023.9790408402182
      sGroup: 2
    - lines_out:
      - L24
      sources_out:
      - S3
      min_fault_a: 1023.9437117994632
      sGroup: 2
    - lines_out:
      - L79
      sources_out:
      - S3
      min_fault_a: 1022.2435692520138
      sGroup: 2
    - lines_out:
      - L23
      sources_out:
      - S3
      min_fault_a: 1020.2945603248679
      sGroup: 2
    - lines_out:
      - L56
      sources_out:
      - S3
      min_fault_a: 1018.248778723713
      sGroup: 2
    - lines_out:
      - L611
      sources_out:
      - S2
      min_fault_a: 1018.1983127646396
      sGroup: 2
    - lines_out:
      - L45
      sources_out:
      - S2
      min_fault_a: 1017.547585604849
      sGroup: 2
    - lines_out:
      - L24
      sources_out:
      - S2
      min_fault_a: 1017.4199944951821
      sGroup: 2
    - lines_out:
      - L611
      sources_out:
      - S6
      min_fault_a: 1016.5807136107585
      sGroup: 2
    - lines_out:
      - L1314
      sources_out:
      - S2
      min_fault_a: 1016.3240659351751
      sGroup: 2
    - lines_out:
      - L1011
      sources_out:
      - S2
      min_fault_a: 1015.6994968906185
      sGroup: 2
    - lines_out:
      - L613
      sources_out:
      - S6
      min_fault_a: 1015.695495835213
      sGroup: 2
    - lines_out:
      - L612
      sources_out:
      - S6
      min_fault_a: 1015.3445508820249
      sGroup: 2
    - lines_out: []
      sources_out:
      - S6
      min_fault_a: 1015.307868450089
      sGroup: 2
    - lines_out:
      - L1213
      sources_out:
      - S6
      min_fault_a: 1015.2691573293497
      sGroup: 2
    - lines_out:
      - L47
      sources_out:
      - S2
      min_fault_a: 1014.8856058081222
      sGroup: 2
    - lines_out:
      - L1011
      sources_out:
      - S6
      min_fault_a: 1014.8655389371169
      sGroup: 2
    - lines_out:
      - L1314
      sources_out:
      - S6
      min_fault_a: 1014.7268505535492
      sGroup: 2
    - lines_out:
      - L613
      sources_out:
      - S2
      min_fault_a: 1014.323497787436
      sGroup: 2
    - lines_out:
      - L47
      sources_out:
      - S6
      min_fault_a: 1014.0099175085838
      sGroup: 2
    - lines_out:
      - L612
      sources_out:
      - S2
      min_fault_a: 1013.20270574885
      sGroup: 2
    - lines_out:
      - L1213
      sources_out:
      - S2
      min_fault_a: 1013.0117631950372
      sGroup: 2
    - lines_out: []
      sources_out:
      - S2
      min_fault_a: 1012.8020541118316
      sGroup: 2
    - lines_out:
      - L914
      sources_out:
      - S2
      min_fault_a: 1012.4950723685039
      sGroup: 2
    - lines_out:
      - L49
      sources_out:
      - S2
      min_fault_a: 1011.6996913391
      sGroup: 2
    - lines_out:
      - L49
      sources_out:
      - S6
      min_fault_a: 1011.4127597627156
      sGroup: 2
    - lines_out:
      - L914
      sources_out:
      - S6
      min_fault_a: 1011.315068461325
      sGroup: 2
    - lines_out:
      - L910
      sources_out:
      - S2
      min_fault_a: 1011.2610920450034
      sGroup: 2
    - lines_out:
      - L910
      sources_out:
      - S6
      min_fault_a: 1010.7771565837834
      sGroup: 2
    - lines_out:
      - L25
      sources_out:
      - S6
      min_fault_a: 1010.293592720771
      sGroup: 2
    - lines_out:
      - L79
      sources_out:
      - S6
      min_fault_a: 1008.6910365273675
      sGroup: 2
    - lines_out:
      - L79
      sources_out:
      - S2
      min_fault_a: 1008.5725656230933
      sGroup: 2
    - lines_out:
      - L24
      sources_out:
      - S6
      min_fault_a: 1006.6923715647814
      sGroup: 2
    - lines_out:
      - L56
      sources_out:
      - S2
      min_fault_a: 1005.8112213149323
      sGroup: 2
    - lines_out:
      - L34
      sources_out:
      - S2
      min_fault_a: 1004.3721793146187
      sGroup: 2
    - lines_out:
      - L34
      sources_out:
      - S6
      min_fault_a: 1001.0378974201348
      sGroup: 2
    - lines_out:
      - L23
      sources_out:
      - S8
      min_fault_a: 970.5738781111036
      sGroup: 2
    - lines_out:
      - L611
      sources_out:
      - S8
      min_fault_a: 966.1560259700383
      sGroup: 2
    - lines_out:
      - L45
      sources_out:
      - S8
      min_fault_a: 966.0379584280088
      sGroup: 2
    - lines_out:
      - L1314
      sources_out:
      - S8
      min_fault_a: 964.3263922054392
      sGroup: 2
    - lines_out:
      - L1011
      sources_out:
      - S8
      min_fault_a: 963.5706796115418
      sGroup: 2
    - lines_out:
      - L613
      sources_out:
      - S8
      min_fault_a: 962.0297948607619
      sGroup: 2
    - lines_out:
      - L612
      sources_out:
      - S8
      min_fault_a: 960.8574615393004
      sGroup: 2
    - lines_out:
      - L1213
      sources_out:
      - S8
      min_fault_a: 960.5921633012737
      sGroup: 2
    - lines_out:
      - L914
      sources_out:
      - S8
      min_fault_a: 960.4333133883429
      sGroup: 2
    - lines_out: []
      sources_out:
      - S8
      min_fault_a: 960.2671294066419
      sGroup: 2
    - lines_out:
      - L78
      sources_out:
      - S8
      min_fault_a: 960.2671116159964
      sGroup: 2
    - lines_out:
      - L78
      sources_out: []
      min_fault_a: 960.2671116159894
      sGroup: 2
    - lines_out:
      - L910
      sources_out:
      - S8
      min_fault_a: 959.0978299263522
      sGroup: 2
    - lines_out:
      - L49
      sources_out:
      - S8
      min_fault_a: 958.2465868730415
      sGroup: 2
    - lines_out:
      - L47
      sources_out:
      - S8
      min_fault_a: 957.6923264642683
      sGroup: 2
    - lines_out:
      - L79
      sources_out:
      - S8
      min_fault_a: 957.5011867812424
      sGroup: 2
    - lines_out:
      - L56
      sources_out:
      - S8
      min_fault_a: 957.0822004431624
      sGroup: 2
    - lines_out:
      - L25
      sources_out:
      - S8
      min_fault_a: 955.9165790495151
      sGroup: 2
    - lines_out:
      - L24
      sources_out:
      - S8
      min_fault_a: 951.570437405864
      sGroup: 3
    - lines_out:
      - L15
      sources_out: []
      min_fault_a: 949.2811248121238
      sGroup: 3
    - lines_out:
      - L34
      sources_out:
      - S8
      min_fault_a: 947.3999920733286
      sGroup: 3
    - lines_out:
      - L23
      sources_out: []
      min_fault_a: 928.990265296637
      sGroup: 3
    - lines_out:
      - L611
      sources_out: []
      min_fault_a: 920.772363458836
      sGroup: 3
    - lines_out:
      - L1314
      sources_out: []
      min_fault_a: 918.6394218847463
      sGroup: 3
    - lines_out:
      - L1011
      sources_out: []
      min_fault_a: 918.1953643739239
      sGroup: 3
    - lines_out:
      - L613
      sources_out: []
      min_fault_a: 917.3254146495922
      sGroup: 3
    - lines_out:
      - L47
      sources_out: []
      min_fault_a: 916.8304291618625
      sGroup: 3
    - lines_out:
      - L612
      sources_out: []
      min_fault_a: 916.2845698783998
      sGroup: 3
    - lines_out:
      - L45
      sources_out: []
      min_fault_a: 916.2599566934117
      sGroup: 3
    - lines_out:
      - L1213
      sources_out: []
      min_fault_a: 916.0740519688277
      sGroup: 3
    - lines_out: []
      sources_out: []
      min_fault_a: 915.8341937921073
      sGroup: 3
    - lines_out:
      - L914
      sources_out: []
      min_fault_a: 914.85357717895
      sGroup: 3
    - lines_out:
      - L49
      sources_out: []
      min_fault_a: 914.1630773723571
      sGroup: 3
    - lines_out:
      - L910
      sources_out: []
      min_fault_a: 913.7811261382336
      sGroup: 3
    - lines_out:
      - L24
      sources_out: []
      min_fault_a: 912.9395497671287
      sGroup: 3
    - lines_out:
      - L25
      sources_out: []
      min_fault_a: 911.8928454108753
      sGroup: 3
    - lines_out:
      - L79
      sources_out: []
      min_fault_a: 910.8855657975348
      sGroup: 3
    - lines_out:
      - L56
      sources_out: []
      min_fault_a: 910.8240867621395
      sGroup: 3
    - lines_out:
      - L34
      sources_out: []
      min_fault_a: 905.4565598022791
      sGroup: 3
  R1213:
    relay: R1213
    width_a: 45.0
    groups:
    - sGroup: 1
      lower_a: 442.45135003680645
      upper_a: 487.45135003680645
      StrVal: 221.22567501840322
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 2
      lower_a: 352.45135003680645
      upper_a: 397.45135003680645
      StrVal: 189.77649943985855
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 3
      lower_a: 307.45135003680645
      upper_a: 352.45135003680645
      StrVal: 189.77649943985855
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 4
      lower_a: 262.45135003680645
      upper_a: 307.45135003680645
      StrVal: 189.77649943985855
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 5
      lower_a: 217.45135003680645
      upper_a: 262.45135003680645
      StrVal: 189.77649943985855
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 6
      lower_a: 172.45135003680645
      upper_a: 217.45135003680645
      StrVal: 172.45135003680645
      TmMult: 0.025
      curve: standard inverse/IEC
    selection:
    - lines_out:
      - L613
      sources_out:
      - S6
      min_fault_a: 487.45135003680645
      sGroup: 1
    - lines_out:
      - L613
      sources_out:
      - S1
      min_fault_a: 485.9727141609076
      sGroup: 1
    - lines_out:
      - L613
      sources_out:
      - S8
      min_fault_a: 479.48182838179355
      sGroup: 1
    - lines_out:
      - L613
      sources_out:
      - S3
      min_fault_a: 476.02415248471897
      sGroup: 1
    - lines_out:
      - L613
      sources_out: []
      min_fault_a: 475.33119979609506
      sGroup: 1
    - lines_out:
      - L613
      sources_out:
      - S2
      min_fault_a: 471.7751667775858
      sGroup: 1
    - lines_out:
      - L914
      sources_out:
      - S6
      min_fault_a: 360.3225602954255
      sGroup: 2
    - lines_out:
      - L1314
      sources_out:
      - S6
      min_fault_a: 343.7419682438604
      sGroup: 3
    - lines_out:
      - L914
      sources_out: []
      min_fault_a: 296.41082162470747
      sGroup: 4
    - lines_out:
      - L914
      sources_out:
      - S2
      min_fault_a: 286.2219671620042
      sGroup: 4
    - lines_out:
      - L1314
      sources_out: []
      min_fault_a: 281.89657611505163
      sGroup: 4
    - lines_out:
      - L914
      sources_out:
      - S3
      min_fault_a: 280.4226064209171
      sGroup: 4
    - lines_out:
      - L611
      sources_out:
      - S8
      min_fault_a: 277.61853544925486
      sGroup: 4
    - lines_out:
      - L611
      sources_out:
      - S1
      min_fault_a: 277.23443671856364
      sGroup: 4
    - lines_out:
      - L914
      sources_out:
      - S8
      min_fault_a: 276.50784295589443
      sGroup: 4
    - lines_out:
      - L611
      sources_out:
      - S3
      min_fault_a: 275.6712773864747
      sGroup: 4
    - lines_out:
      - L1314
      sources_out:
      - S2
      min_fault_a: 273.0161281538633
      sGroup: 4
    - lines_out:
      - L611
      sources_out:
      - S2
      min_fault_a: 272.20972444820814
      sGroup: 4
    - lines_out:
      - L611
      sources_out: []
      min_fault_a: 271.5828897258381
      sGroup: 4
    - lines_out:
      - L1314
      sources_out:
      - S3
      min_fault_a: 269.27925759663094
      sGroup: 4
    - lines_out:
      - L79
      sources_out:
      - S6
      min_fault_a: 267.49827717048635
      sGroup: 4
    - lines_out:
      - L914
      sources_out:
      - S1
      min_fault_a: 267.44569412371925
      sGroup: 4
    - lines_out:
      - L1011
      sources_out:
      - S8
      min_fault_a: 267.06241146399907
      sGroup: 4
    - lines_out:
      - L1011
      sources_out:
      - S1
      min_fault_a: 266.25999350012523
      sGroup: 4
    - lines_out:
      - L1314
      sources_out:
      - S8
      min_fault_a: 265.3657628922829
      sGroup: 4
    - lines_out:
      - L79
      sources_out:
      - S1
      min_fault_a: 263.5287922257377
      sGroup: 4
    - lines_out:
      - L1011
      sources_out:
      - S3
      min_fault_a: 261.82059425823854
      sGroup: 5
    - lines_out:
      - L1011
      sources_out:
      - S2
      min_fault_a: 261.6545167073928
      sGroup: 5
    - lines_out:
      - L1011
      sources_out: []
      min_fault_a: 260.9718725781345
      sGroup: 5
    - lines_out:
      - L49
      sources_out:
      - S1
      min_fault_a: 259.8100507576536
      sGroup: 5
    - lines_out:
      - L24
      sources_out:
      - S1
      min_fault_a: 259.41878838060245
      sGroup: 5
    - lines_out:
      - L34
      sources_out:
      - S1
      min_fault_a: 259.3760132986348
      sGroup: 5
    - lines_out:
      - L47
      sources_out:
      - S6
      min_fault_a: 258.86425159234227
      sGroup: 5
    - lines_out: []
      sources_out:
      - S1
      min_fault_a: 257.78623357817605
      sGroup: 5
    - lines_out:
      - L47
      sources_out:
      - S1
      min_fault_a: 257.78256698360866
      sGroup: 5
    - lines_out:
      - L79
      sources_out: []
      min_fault_a: 257.4914974727934
      sGroup: 5
    - lines_out:
      - L45
      sources_out:
      - S1
      min_fault_a: 257.3080566098756
      sGroup: 5
    - lines_out:
      - L12
      sources_out:
      - S1
      min_fault_a: 256.93925409471734
      sGroup: 5
    - lines_out:
      - L15
      sources_out:
      - S1
      min_fault_a: 256.93870310547
      sGroup: 5
    - lines_out:
      - L23
      sources_out:
      - S1
      min_fault_a: 256.36288075307226
      sGroup: 5
    - lines_out:
      - L45
      sources_out:
      - S8
      min_fault_a: 256.30532736736734
      sGroup: 5
    - lines_out:
      - L56
      sources_out:
      - S1
      min_fault_a: 256.2045596132455
      sGroup: 5
    - lines_out:
      - L25
      sources_out:
      - S1
      min_fault_a: 255.4280255045492
      sGroup: 5
    - lines_out: []
      sources_out:
      - S8
      min_fault_a: 255.09591290110643
      sGroup: 5
    - lines_out:
      - L78
      sources_out: []
      min_fault_a: 255.09591178634417
      sGroup: 5
    - lines_out:
      - L78
      sources_out:
      - S8
      min_fault_a: 255.09591178634355
      sGroup: 5
    - lines_out:
      - L12
      sources_out:
      - S8
      min_fault_a: 255.07860228540883
      sGroup: 5
    - lines_out:
      - L47
      sources_out:
      - S8
      min_fault_a: 254.876930382768
      sGroup: 5
    - lines_out:
      - L79
      sources_out:
      - S8
      min_fault_a: 254.8699427150356
      sGroup: 5
    - lines_out:
      - L23
      sources_out:
      - S8
      min_fault_a: 254.4340162922006
      sGroup: 5
    - lines_out:
      - L79
      sources_out:
      - S3
      min_fault_a: 254.40675481694487
      sGroup: 5
    - lines_out:
      - L34
      sources_out: []
      min_fault_a: 254.0226012627592
      sGroup: 5
    - lines_out:
      - L49
      sources_out: []
      min_fault_a: 253.9982554406095
      sGroup: 5
    - lines_out:
      - L49
      sources_out:
      - S8
      min_fault_a: 253.89467542781782
      sGroup: 5
    - lines_out:
      - L34
      sources_out:
      - S8
      min_fault_a: 253.8074981425582
      sGroup: 5
    - lines_out:
      - L24
      sources_out:
      - S8
      min_fault_a: 253.66038940821971
      sGroup: 5
    - lines_out:
      - L24
      sources_out: []
      min_fault_a: 253.38405689570547
      sGroup: 5
    - lines_out:
      - L79
      sources_out:
      - S2
      min_fault_a: 253.3157597725255
      sGroup: 5
    - lines_out:
      - L78
      sources_out:
      - S3
      min_fault_a: 252.9254883394404
      sGroup: 5
    - lines_out:
      - L45
      sources_out:
      - S3
      min_fault_a: 252.60796290054304
      sGroup: 5
    - lines_out:
      - L12
      sources_out: []
      min_fault_a: 252.58685117641048
      sGroup: 5
    - lines_out: []
      sources_out: []
      min_fault_a: 252.3051892453461
      sGroup: 5
    - lines_out:
      - L24
      sources_out:
      - S2
      min_fault_a: 252.29974696130532
      sGroup: 5
    - lines_out:
      - L45
      sources_out:
      - S2
      min_fault_a: 252.18924180328193
      sGroup: 5
    - lines_out:
      - L47
      sources_out: []
      min_fault_a: 252.05388855083078
      sGroup: 5
    - lines_out: []
      sources_out:
      - S2
      min_fault_a: 251.79635994237637
      sGroup: 5
    - lines_out:
      - L24
      sources_out:
      - S3
      min_fault_a: 251.69442419004756
      sGroup: 5
    - lines_out:
      - L15
      sources_out: []
      min_fault_a: 251.6857464100505
      sGroup: 5
    - lines_out:
      - L45
      sources_out: []
      min_fault_a: 251.50077223047518
      sGroup: 5
    - lines_out:
      - L23
      sources_out:
      - S3
      min_fault_a: 251.43003162964084
      sGroup: 5
    - lines_out:
      - L23
      sources_out: []
      min_fault_a: 251.3923570902242
      sGroup: 5
    - lines_out:
      - L78
      sources_out:
      - S2
      min_fault_a: 251.30078985101386
      sGroup: 5
    - lines_out:
      - L25
      sources_out:
      - S2
      min_fault_a: 251.17571281470774
      sGroup: 5
    - lines_out:
      - L47
      sources_out:
      - S2
      min_fault_a: 251.1637382353005
      sGroup: 5
    - lines_out:
      - L49
      sources_out:
      - S3
      min_fault_a: 251.1247105557705
      sGroup: 5
    - lines_out:
      - L23
      sources_out:
      - S2
      min_fault_a: 250.6507107948458
      sGroup: 5
    - lines_out: []
      sources_out:
      - S3
      min_fault_a: 250.0282549514866
      sGroup: 5
    - lines_out:
      - L34
      sources_out:
      - S2
      min_fault_a: 249.99936299349858
      sGroup: 5
    - lines_out:
      - L25
      sources_out: []
      min_fault_a: 249.94357605769832
      sGroup: 5
    - lines_out:
      - L49
      sources_out:
      - S2
      min_fault_a: 249.89078048740112
      sGroup: 5
    - lines_out:
      - L34
      sources_out:
      - S3
      min_fault_a: 249.8102559904173
      sGroup: 5
    - lines_out:
      - L56
      sources_out: []
      min_fault_a: 249.77372829625065
      sGroup: 5
    - lines_out:
      - L12
      sources_out:
      - S3
      min_fault_a: 249.5873196465129
      sGroup: 5
    - lines_out:
      - L1314
      sources_out:
      - S1
      min_fault_a: 249.418415868507
      sGroup: 5
    - lines_out:
      - L25
      sources_out:
      - S8
      min_fault_a: 249.27861775526455
      sGroup: 5
    - lines_out:
      - L78
      sources_out:
      - S6
      min_fault_a: 249.1065069517026
      sGroup: 5
    - lines_out:
      - L47
      sources_out:
      - S3
      min_fault_a: 248.8606976306757
      sGroup: 5
    - lines_out:
      - L25
      sources_out:
      - S3
      min_fault_a: 248.8237448761976
      sGroup: 5
    - lines_out:
      - L56
      sources_out:
      - S2
      min_fault_a: 248.10008556611155
      sGroup: 5
    - lines_out:
      - L12
      sources_out:
      - S2
      min_fault_a: 248.08691796393887
      sGroup: 5
    - lines_out:
      - L15
      sources_out:
      - S8
      min_fault_a: 248.08113264348142
      sGroup: 5
    - lines_out:
      - L56
      sources_out:
      - S8
      min_fault_a: 247.49388396578868
      sGroup: 5
    - lines_out:
      - L910
      sources_out:
      - S1
      min_fault_a: 247.4071642296962
      sGroup: 5
    - lines_out:
      - L56
      sources_out:
      - S3
      min_fault_a: 246.72169515713068
      sGroup: 5
    - lines_out:
      - L910
      sources_out:
      - S8
      min_fault_a: 245.1942736584038
      sGroup: 5
    - lines_out:
      - L15
      sources_out:
      - S2
      min_fault_a: 243.9652581799098
      sGroup: 5
    - lines_out:
      - L45
      sources_out:
      - S6
      min_fault_a: 243.6143970891749
      sGroup: 5
    - lines_out:
      - L15
      sources_out:
      - S3
      min_fault_a: 243.57928386064518
      sGroup: 5
    - lines_out:
      - L910
      sources_out:
      - S3
      min_fault_a: 243.4192779813119
      sGroup: 5
    - lines_out:
      - L910
      sources_out: []
      min_fault_a: 242.29927315957303
      sGroup: 5
    - lines_out:
      - L78
      sources_out:
      - S1
      min_fault_a: 241.54206266573706
      sGroup: 5
    - lines_out:
      - L910
      sources_out:
      - S2
      min_fault_a: 239.78193010003127
      sGroup: 5
    - lines_out:
      - L24
      sources_out:
      - S6
      min_fault_a: 238.19991554820191
      sGroup: 5
    - lines_out:
      - L49
      sources_out:
      - S6
      min_fault_a: 236.7995766511343
      sGroup: 5
    - lines_out:
      - L34
      sources_out:
      - S6
      min_fault_a: 235.21131753234684
      sGroup: 5
    - lines_out: []
      sources_out:
      - S6
      min_fault_a: 233.00143226138937
      sGroup: 5
    - lines_out:
      - L23
      sources_out:
      - S6
      min_fault_a: 230.48839679588664
      sGroup: 5
    - lines_out:
      - L25
      sources_out:
      - S6
      min_fault_a: 226.56295219996582
      sGroup: 5
    - lines_out:
      - L12
      sources_out:
      - S6
      min_fault_a: 222.391495426242
      sGroup: 5
    - lines_out:
      - L611
      sources_out:
      - S6
      min_fault_a: 208.13373208290218
      sGroup: 6
    - lines_out:
      - L1011
      sources_out:
      - S6
      min_fault_a: 206.0521534857205
      sGroup: 6
    - lines_out:
      - L910
      sources_out:
      - S6
      min_fault_a: 204.67527984093041
      sGroup: 6
  R126:
    relay: R126
    width_a: 33.42305163056065
    groups:
    - sGroup: 1
      lower_a: 334.2305163056065
      upper_a: 367.6535679361672
      StrVal: 334.2305163056065
      TmMult: 0.025
      curve: standard inverse/IEC
    selection: []
  R1312:
    relay: R1312
    width_a: 90.0
    groups:
    - sGroup: 1
      lower_a: 847.6966039672493
      upper_a: 937.6966039672493
      StrVal: 423.84830198362465
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 2
      lower_a: 667.6966039672493
      upper_a: 757.6966039672493
      StrVal: 333.84830198362465
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 3
      lower_a: 577.6966039672493
      upper_a: 667.6966039672493
      StrVal: 288.84830198362465
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 4
      lower_a: 487.6966039672493
      upper_a: 577.6966039672493
      StrVal: 243.84830198362465
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 5
      lower_a: 397.6966039672493
      upper_a: 487.6966039672493
      StrVal: 198.84830198362465
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 6
      lower_a: 307.6966039672493
      upper_a: 397.6966039672493
      StrVal: 189.77649943985855
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 7
      lower_a: 217.6966039672493
      upper_a: 307.6966039672493
      StrVal: 189.77649943985855
      TmMult: 0.025
      curve: standard inverse/IEC
    selection:
    - lines_out:
      - L612
      sources_out:
      - S6
      min_fault_a: 937.6966039672493
      sGroup: 1
    - lines_out:
      - L612
      sources_out: []
      min_fault_a: 748.7565863744862
      sGroup: 2
    - lines_out:
      - L612
      sources_out:
      - S1
      min_fault_a: 736.6253397304112
      sGroup: 2
    - lines_out:
      - L612
      sources_out:
      - S2
      min_fault_a: 727.2722369332107
      sGroup: 2
    - lines_out:
      - L612
      sources_out:
      - S8
      min_fault_a: 723.8728596234746
      sGroup: 2
    - lines_out:
      - L612
      sources_out:
      - S3
      min_fault_a: 715.6611188452373
      sGroup: 2
    - lines_out:
      - L910
      sources_out:
      - S6
      min_fault_a: 592.6304742672017
      sGroup: 3
    - lines_out:
      - L1011
      sources_out:
      - S6
      min_fault_a: 574.2017262286146
      sGroup: 4
    - lines_out:
      - L611
      sources_out:
      - S6
      min_fault_a: 553.3255690192664
      sGroup: 4
    - lines_out:
      - L78
      sources_out:
      - S6
      min_fault_a: 503.9604908202655
      sGroup: 4
    - lines_out:
      - L56
      sources_out:
      - S6
      min_fault_a: 487.85549971231865
      sGroup: 4
    - lines_out:
      - L79
      sources_out:
      - S6
      min_fault_a: 487.3224447170953
      sGroup: 5
    - lines_out:
      - L45
      sources_out:
      - S6
      min_fault_a: 486.66850233091185
      sGroup: 5
    - lines_out:
      - L47
      sources_out:
      - S6
      min_fault_a: 482.64657807085126
      sGroup: 5
    - lines_out:
      - L23
      sources_out:
      - S6
      min_fault_a: 478.2956471913742
      sGroup: 5
    - lines_out: []
      sources_out:
      - S6
      min_fault_a: 475.6904581745771
      sGroup: 5
    - lines_out:
      - L25
      sources_out:
      - S6
      min_fault_a: 469.2993589667435
      sGroup: 5
    - lines_out:
      - L12
      sources_out:
      - S6
      min_fault_a: 454.8846914468493
      sGroup: 5
    - lines_out:
      - L1011
      sources_out: []
      min_fault_a: 453.0377311358807
      sGroup: 5
    - lines_out:
      - L24
      sources_out:
      - S6
      min_fault_a: 451.57472230253376
      sGroup: 5
    - lines_out:
      - L910
      sources_out: []
      min_fault_a: 447.30485848175505
      sGroup: 5
    - lines_out:
      - L34
      sources_out:
      - S6
      min_fault_a: 441.84367054801044
      sGroup: 5
    - lines_out:
      - L611
      sources_out: []
      min_fault_a: 441.8020118494691
      sGroup: 5
    - lines_out:
      - L49
      sources_out:
      - S6
      min_fault_a: 440.31888130373187
      sGroup: 5
    - lines_out:
      - L910
      sources_out:
      - S8
      min_fault_a: 434.0094918090979
      sGroup: 5
    - lines_out:
      - L910
      sources_out:
      - S1
      min_fault_a: 424.9495517849149
      sGroup: 5
    - lines_out:
      - L47
      sources_out: []
      min_fault_a: 424.18142547559603
      sGroup: 5
    - lines_out:
      - L1011
      sources_out:
      - S1
      min_fault_a: 423.98452316233505
      sGroup: 5
    - lines_out:
      - L1011
      sources_out:
      - S8
      min_fault_a: 420.7760697155104
      sGroup: 5
    - lines_out:
      - L15
      sources_out:
      - S6
      min_fault_a: 419.7239261741341
      sGroup: 5
    - lines_out:
      - L910
      sources_out:
      - S2
      min_fault_a: 418.55905673311526
      sGroup: 5
    - lines_out:
      - L1011
      sources_out:
      - S2
      min_fault_a: 418.5382178554689
      sGroup: 5
    - lines_out:
      - L611
      sources_out:
      - S2
      min_fault_a: 414.4676889798628
      sGroup: 5
    - lines_out:
      - L611
      sources_out:
      - S1
      min_fault_a: 414.41627656317087
      sGroup: 5
    - lines_out:
      - L45
      sources_out: []
      min_fault_a: 413.2938282735079
      sGroup: 5
    - lines_out:
      - L47
      sources_out:
      - S2
      min_fault_a: 410.5385157121259
      sGroup: 5
    - lines_out:
      - L45
      sources_out:
      - S8
      min_fault_a: 405.3457475074361
      sGroup: 5
    - lines_out:
      - L910
      sources_out:
      - S3
      min_fault_a: 404.48158744899507
      sGroup: 5
    - lines_out:
      - L611
      sources_out:
      - S8
      min_fault_a: 401.6999307078979
      sGroup: 5
    - lines_out: []
      sources_out:
      - S8
      min_fault_a: 400.18259261334435
      sGroup: 5
    - lines_out:
      - L78
      sources_out:
      - S8
      min_fault_a: 400.1825782812068
      sGroup: 5
    - lines_out:
      - L78
      sources_out: []
      min_fault_a: 400.18257828120545
      sGroup: 5
    - lines_out:
      - L1011
      sources_out:
      - S3
      min_fault_a: 400.1018251035339
      sGroup: 5
    - lines_out:
      - L23
      sources_out:
      - S8
      min_fault_a: 399.4159876370957
      sGroup: 5
    - lines_out:
      - L23
      sources_out: []
      min_fault_a: 398.5419720346887
      sGroup: 5
    - lines_out: []
      sources_out: []
      min_fault_a: 398.4972568899868
      sGroup: 5
    - lines_out:
      - L47
      sources_out:
      - S3
      min_fault_a: 398.2058642448206
      sGroup: 5
    - lines_out:
      - L47
      sources_out:
      - S8
      min_fault_a: 397.00553274826126
      sGroup: 6
    - lines_out:
      - L611
      sources_out:
      - S3
      min_fault_a: 394.34548987698673
      sGroup: 6
    - lines_out:
      - L12
      sources_out: []
      min_fault_a: 393.4746108807271
      sGroup: 6
    - lines_out:
      - L45
      sources_out:
      - S2
      min_fault_a: 391.7811173740782
      sGroup: 6
    - lines_out:
      - L79
      sources_out: []
      min_fault_a: 388.72926875768826
      sGroup: 6
    - lines_out:
      - L25
      sources_out:
      - S8
      min_fault_a: 387.8553438116241
      sGroup: 6
    - lines_out:
      - L56
      sources_out:
      - S1
      min_fault_a: 387.00915925757715
      sGroup: 6
    - lines_out:
      - L24
      sources_out: []
      min_fault_a: 386.9728826454764
      sGroup: 6
    - lines_out:
      - L45
      sources_out:
      - S1
      min_fault_a: 386.4515022900571
      sGroup: 6
    - lines_out:
      - L12
      sources_out:
      - S8
      min_fault_a: 385.85522073466257
      sGroup: 6
    - lines_out:
      - L25
      sources_out: []
      min_fault_a: 384.929884393524
      sGroup: 6
    - lines_out:
      - L613
      sources_out:
      - S6
      min_fault_a: 382.74768151556947
      sGroup: 6
    - lines_out:
      - L23
      sources_out:
      - S2
      min_fault_a: 382.6934736905476
      sGroup: 6
    - lines_out:
      - L47
      sources_out:
      - S1
      min_fault_a: 382.04413389817194
      sGroup: 6
    - lines_out: []
      sources_out:
      - S2
      min_fault_a: 380.7080300421688
      sGroup: 6
    - lines_out:
      - L23
      sources_out:
      - S1
      min_fault_a: 380.38905633845036
      sGroup: 6
    - lines_out:
      - L12
      sources_out:
      - S1
      min_fault_a: 379.78600280886707
      sGroup: 6
    - lines_out:
      - L15
      sources_out:
      - S1
      min_fault_a: 379.78398329788666
      sGroup: 6
    - lines_out: []
      sources_out:
      - S1
      min_fault_a: 379.6548927251699
      sGroup: 6
    - lines_out:
      - L25
      sources_out:
      - S1
      min_fault_a: 379.3125361695365
      sGroup: 6
    - lines_out:
      - L56
      sources_out:
      - S8
      min_fault_a: 379.30018178204523
      sGroup: 6
    - lines_out:
      - L78
      sources_out:
      - S2
      min_fault_a: 378.22213109218217
      sGroup: 6
    - lines_out:
      - L45
      sources_out:
      - S3
      min_fault_a: 377.5121168216704
      sGroup: 6
    - lines_out:
      - L56
      sources_out: []
      min_fault_a: 376.6403694875528
      sGroup: 6
    - lines_out:
      - L34
      sources_out: []
      min_fault_a: 375.5587792792338
      sGroup: 6
    - lines_out:
      - L79
      sources_out:
      - S2
      min_fault_a: 374.8711900708169
      sGroup: 6
    - lines_out:
      - L24
      sources_out:
      - S1
      min_fault_a: 374.57430298694055
      sGroup: 6
    - lines_out:
      - L24
      sources_out:
      - S2
      min_fault_a: 373.7062036617347
      sGroup: 6
    - lines_out:
      - L24
      sources_out:
      - S8
      min_fault_a: 371.79097636289964
      sGroup: 6
    - lines_out:
      - L79
      sources_out:
      - S8
      min_fault_a: 370.25979420722535
      sGroup: 6
    - lines_out:
      - L25
      sources_out:
      - S2
      min_fault_a: 370.1219576885488
      sGroup: 6
    - lines_out:
      - L34
      sources_out:
      - S1
      min_fault_a: 369.98114854852287
      sGroup: 6
    - lines_out:
      - L56
      sources_out:
      - S2
      min_fault_a: 369.83387191902005
      sGroup: 6
    - lines_out: []
      sources_out:
      - S3
      min_fault_a: 367.4209009597002
      sGroup: 6
    - lines_out:
      - L15
      sources_out: []
      min_fault_a: 366.35021795147304
      sGroup: 6
    - lines_out:
      - L23
      sources_out:
      - S3
      min_fault_a: 365.68108899962454
      sGroup: 6
    - lines_out:
      - L49
      sources_out: []
      min_fault_a: 364.98536484461397
      sGroup: 6
    - lines_out:
      - L12
      sources_out:
      - S2
      min_fault_a: 364.488003271704
      sGroup: 6
    - lines_out:
      - L56
      sources_out:
      - S3
      min_fault_a: 364.36233595483105
      sGroup: 6
    - lines_out:
      - L49
      sources_out:
      - S1
      min_fault_a: 363.86868429428637
      sGroup: 6
    - lines_out:
      - L79
      sources_out:
      - S3
      min_fault_a: 363.4765150961489
      sGroup: 6
    - lines_out:
      - L49
      sources_out:
      - S8
      min_fault_a: 363.1990975752345
      sGroup: 6
    - lines_out:
      - L34
      sources_out:
      - S3
      min_fault_a: 361.6193990322231
      sGroup: 6
    - lines_out:
      - L34
      sources_out:
      - S2
      min_fault_a: 360.9260500766861
      sGroup: 6
    - lines_out:
      - L24
      sources_out:
      - S3
      min_fault_a: 360.4182218095385
      sGroup: 6
    - lines_out:
      - L25
      sources_out:
      - S3
      min_fault_a: 360.0904905607082
      sGroup: 6
    - lines_out:
      - L34
      sources_out:
      - S8
      min_fault_a: 359.7883510930052
      sGroup: 6
    - lines_out:
      - L15
      sources_out:
      - S2
      min_fault_a: 355.5838481890568
      sGroup: 6
    - lines_out:
      - L78
      sources_out:
      - S3
      min_fault_a: 355.5323309837057
      sGroup: 6
    - lines_out:
      - L914
      sources_out:
      - S6
      min_fault_a: 353.94110255634325
      sGroup: 6
    - lines_out:
      - L49
      sources_out:
      - S2
      min_fault_a: 350.7979447262105
      sGroup: 6
    - lines_out:
      - L12
      sources_out:
      - S3
      min_fault_a: 350.72847562957395
      sGroup: 6
    - lines_out:
      - L15
      sources_out:
      - S3
      min_fault_a: 348.99255026248784
      sGroup: 6
    - lines_out:
      - L79
      sources_out:
      - S1
      min_fault_a: 348.0175799903495
      sGroup: 6
    - lines_out:
      - L15
      sources_out:
      - S8
      min_fault_a: 347.7039204311422
      sGroup: 6
    - lines_out:
      - L1314
      sources_out:
      - S6
      min_fault_a: 343.7419681399852
      sGroup: 6
    - lines_out:
      - L49
      sources_out:
      - S3
      min_fault_a: 343.44529254604583
      sGroup: 6
    - lines_out:
      - L613
      sources_out:
      - S1
      min_fault_a: 342.20243040471297
      sGroup: 6
    - lines_out:
      - L613
      sources_out: []
      min_fault_a: 339.1942827398727
      sGroup: 6
    - lines_out:
      - L78
      sources_out:
      - S1
      min_fault_a: 332.9412074781993
      sGroup: 6
    - lines_out:
      - L613
      sources_out:
      - S8
      min_fault_a: 331.76181711666965
      sGroup: 6
    - lines_out:
      - L613
      sources_out:
      - S2
      min_fault_a: 324.42087453977535
      sGroup: 6
    - lines_out:
      - L613
      sources_out:
      - S3
      min_fault_a: 314.6879409488243
      sGroup: 6
    - lines_out:
      - L914
      sources_out: []
      min_fault_a: 286.51815073023397
      sGroup: 7
    - lines_out:
      - L1314
      sources_out: []
      min_fault_a: 281.8965760239867
      sGroup: 7
    - lines_out:
      - L914
      sources_out:
      - S2
      min_fault_a: 276.22817514007033
      sGroup: 7
    - lines_out:
      - L1314
      sources_out:
      - S2
      min_fault_a: 273.01612806232686
      sGroup: 7
    - lines_out:
      - L914
      sources_out:
      - S3
      min_fault_a: 271.2224708795713
      sGroup: 7
    - lines_out:
      - L1314
      sources_out:
      - S3
      min_fault_a: 269.2792575079833
      sGroup: 7
    - lines_out:
      - L914
      sources_out:
      - S8
      min_fault_a: 268.1592179383385
      sGroup: 7
    - lines_out:
      - L914
      sources_out:
      - S1
      min_fault_a: 266.8636656914855
      sGroup: 7
    - lines_out:
      - L1314
      sources_out:
      - S8
      min_fault_a: 265.36576280093897
      sGroup: 7
    - lines_out:
      - L1314
      sources_out:
      - S1
      min_fault_a: 249.4184157843672
      sGroup: 7
  R1314:
    relay: R1314
    width_a: 80.0
    groups:
    - sGroup: 1
      lower_a: 721.7152064130051
      upper_a: 801.7152064130051
      StrVal: 360.8576032065026
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 2
      lower_a: 561.7152064130051
      upper_a: 641.7152064130051
      StrVal: 302.03944152740786
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 3
      lower_a: 481.71520641300515
      upper_a: 561.7152064130051
      StrVal: 302.03944152740786
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 4
      lower_a: 401.71520641300515
      upper_a: 481.71520641300515
      StrVal: 302.03944152740786
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 5
      lower_a: 321.71520641300515
      upper_a: 401.71520641300515
      StrVal: 302.03944152740786
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 6
      lower_a: 241.71520641300515
      upper_a: 321.71520641300515
      StrVal: 241.71520641300515
      TmMult: 0.025
      curve: standard inverse/IEC
    selection:
    - lines_out:
      - L914
      sources_out:
      - S6
      min_fault_a: 801.7152064130051
      sGroup: 1
    - lines_out:
      - L914
      sources_out: []
      min_fault_a: 630.1027129698022
      sGroup: 2
    - lines_out:
      - L914
      sources_out:
      - S2
      min_fault_a: 616.0335706170953
      sGroup: 2
    - lines_out:
      - L914
      sources_out:
      - S8
      min_fault_a: 612.9322809628898
      sGroup: 2
    - lines_out:
      - L914
      sources_out:
      - S1
      min_fault_a: 612.2435515470382
      sGroup: 2
    - lines_out:
      - L914
      sources_out:
      - S3
      min_fault_a: 612.1102977512192
      sGroup: 2
    - lines_out:
      - L611
      sources_out:
      - S8
      min_fault_a: 593.4354843070253
      sGroup: 2
    - lines_out:
      - L611
      sources_out:
      - S3
      min_fault_a: 588.9740006594102
      sGroup: 2
    - lines_out:
      - L611
      sources_out:
      - S1
      min_fault_a: 587.9900717401205
      sGroup: 2
    - lines_out:
      - L611
      sources_out:
      - S2
      min_fault_a: 577.2367832778014
      sGroup: 2
    - lines_out:
      - L611
      sources_out: []
      min_fault_a: 573.2472565388836
      sGroup: 2
    - lines_out:
      - L1011
      sources_out:
      - S8
      min_fault_a: 559.6217287549221
      sGroup: 3
    - lines_out:
      - L1011
      sources_out:
      - S3
      min_fault_a: 555.2960209497845
      sGroup: 3
    - lines_out:
      - L1011
      sources_out:
      - S1
      min_fault_a: 553.258378274858
      sGroup: 3
    - lines_out:
      - L1011
      sources_out:
      - S2
      min_fault_a: 543.4018992976787
      sGroup: 3
    - lines_out:
      - L1011
      sources_out: []
      min_fault_a: 542.8558999357119
      sGroup: 3
    - lines_out:
      - L79
      sources_out:
      - S6
      min_fault_a: 512.9576394994036
      sGroup: 3
    - lines_out:
      - L79
      sources_out:
      - S1
      min_fault_a: 512.3035702581493
      sGroup: 3
    - lines_out:
      - L910
      sources_out:
      - S8
      min_fault_a: 510.9620022473603
      sGroup: 3
    - lines_out:
      - L47
      sources_out:
      - S8
      min_fault_a: 509.25339787697897
      sGroup: 3
    - lines_out:
      - L49
      sources_out:
      - S1
      min_fault_a: 507.3930488537641
      sGroup: 3
    - lines_out:
      - L34
      sources_out:
      - S1
      min_fault_a: 507.35636474092
      sGroup: 3
    - lines_out:
      - L45
      sources_out:
      - S8
      min_fault_a: 507.2987703126209
      sGroup: 3
    - lines_out:
      - L78
      sources_out:
      - S3
      min_fault_a: 507.10452485848265
      sGroup: 3
    - lines_out:
      - L24
      sources_out:
      - S1
      min_fault_a: 506.6487333158078
      sGroup: 3
    - lines_out:
      - L79
      sources_out:
      - S3
      min_fault_a: 506.4340627660023
      sGroup: 3
    - lines_out:
      - L34
      sources_out:
      - S8
      min_fault_a: 506.413239294516
      sGroup: 3
    - lines_out:
      - L79
      sources_out:
      - S8
      min_fault_a: 505.9267054985788
      sGroup: 3
    - lines_out:
      - L24
      sources_out:
      - S8
      min_fault_a: 505.83798358494727
      sGroup: 3
    - lines_out:
      - L49
      sources_out:
      - S8
      min_fault_a: 505.6617586694164
      sGroup: 3
    - lines_out:
      - L45
      sources_out:
      - S3
      min_fault_a: 504.28591673489734
      sGroup: 3
    - lines_out:
      - L910
      sources_out:
      - S1
      min_fault_a: 503.7276528150431
      sGroup: 3
    - lines_out:
      - L910
      sources_out:
      - S3
      min_fault_a: 503.1403237430763
      sGroup: 3
    - lines_out: []
      sources_out:
      - S1
      min_fault_a: 501.6693162041902
      sGroup: 3
    - lines_out:
      - L47
      sources_out:
      - S1
      min_fault_a: 501.5765319930273
      sGroup: 3
    - lines_out:
      - L79
      sources_out:
      - S2
      min_fault_a: 501.4946709336564
      sGroup: 3
    - lines_out:
      - L24
      sources_out:
      - S3
      min_fault_a: 501.3976838969756
      sGroup: 3
    - lines_out:
      - L79
      sources_out: []
      min_fault_a: 501.3904522214448
      sGroup: 3
    - lines_out:
      - L45
      sources_out:
      - S1
      min_fault_a: 501.1813543480318
      sGroup: 3
    - lines_out:
      - L23
      sources_out:
      - S3
      min_fault_a: 500.518710895377
      sGroup: 3
    - lines_out:
      - L78
      sources_out:
      - S2
      min_fault_a: 500.455945811317
      sGroup: 3
    - lines_out:
      - L12
      sources_out:
      - S8
      min_fault_a: 499.26258716986234
      sGroup: 3
    - lines_out:
      - L12
      sources_out:
      - S1
      min_fault_a: 499.2215428235899
      sGroup: 3
    - lines_out:
      - L15
      sources_out:
      - S1
      min_fault_a: 499.2180800211
      sGroup: 3
    - lines_out: []
      sources_out:
      - S8
      min_fault_a: 499.21587132108436
      sGroup: 3
    - lines_out:
      - L78
      sources_out: []
      min_fault_a: 499.2158668547272
      sGroup: 3
    - lines_out:
      - L78
      sources_out:
      - S8
      min_fault_a: 499.2158668547262
      sGroup: 3
    - lines_out:
      - L49
      sources_out:
      - S3
      min_fault_a: 498.7067887385934
      sGroup: 3
    - lines_out:
      - L23
      sources_out:
      - S1
      min_fault_a: 497.72112537089134
      sGroup: 3
    - lines_out:
      - L34
      sources_out: []
      min_fault_a: 497.653776930499
      sGroup: 3
    - lines_out:
      - L23
      sources_out:
      - S8
      min_fault_a: 496.92487117366437
      sGroup: 3
    - lines_out:
      - L12
      sources_out:
      - S3
      min_fault_a: 496.9035042381884
      sGroup: 3
    - lines_out: []
      sources_out:
      - S3
      min_fault_a: 495.6574012676788
      sGroup: 3
    - lines_out:
      - L56
      sources_out:
      - S1
      min_fault_a: 495.42989164610975
      sGroup: 3
    - lines_out:
      - L24
      sources_out: []
      min_fault_a: 495.37867292603005
      sGroup: 3
    - lines_out:
      - L25
      sources_out:
      - S1
      min_fault_a: 494.90132846381294
      sGroup: 3
    - lines_out:
      - L34
      sources_out:
      - S3
      min_fault_a: 494.81773788159245
      sGroup: 3
    - lines_out:
      - L910
      sources_out:
      - S2
      min_fault_a: 494.6931194475239
      sGroup: 3
    - lines_out:
      - L34
      sources_out:
      - S2
      min_fault_a: 494.55857168316624
      sGroup: 3
    - lines_out:
      - L49
      sources_out:
      - S2
      min_fault_a: 493.40741639545007
      sGroup: 3
    - lines_out:
      - L49
      sources_out: []
      min_fault_a: 493.0139290315956
      sGroup: 3
    - lines_out:
      - L25
      sources_out:
      - S8
      min_fault_a: 492.1946080784536
      sGroup: 3
    - lines_out:
      - L25
      sources_out:
      - S3
      min_fault_a: 492.1586440906915
      sGroup: 3
    - lines_out:
      - L47
      sources_out:
      - S3
      min_fault_a: 491.83902574398195
      sGroup: 3
    - lines_out: []
      sources_out: []
      min_fault_a: 491.6740917114976
      sGroup: 3
    - lines_out:
      - L56
      sources_out: []
      min_fault_a: 491.40759644412503
      sGroup: 3
    - lines_out:
      - L45
      sources_out:
      - S2
      min_fault_a: 491.1079569682003
      sGroup: 3
    - lines_out:
      - L12
      sources_out: []
      min_fault_a: 490.99134513309946
      sGroup: 3
    - lines_out:
      - L24
      sources_out:
      - S2
      min_fault_a: 490.92892590323265
      sGroup: 3
    - lines_out:
      - L47
      sources_out: []
      min_fault_a: 490.79008725943777
      sGroup: 3
    - lines_out:
      - L15
      sources_out:
      - S8
      min_fault_a: 490.7164321006614
      sGroup: 3
    - lines_out:
      - L47
      sources_out:
      - S6
      min_fault_a: 490.5824066445894
      sGroup: 3
    - lines_out:
      - L910
      sources_out: []
      min_fault_a: 490.25563813640605
      sGroup: 3
    - lines_out:
      - L15
      sources_out: []
      min_fault_a: 490.0784281164414
      sGroup: 3
    - lines_out:
      - L12
      sources_out:
      - S2
      min_fault_a: 490.0472248839421
      sGroup: 3
    - lines_out:
      - L45
      sources_out: []
      min_fault_a: 490.0446305641294
      sGroup: 3
    - lines_out:
      - L56
      sources_out:
      - S2
      min_fault_a: 489.2556631018928
      sGroup: 3
    - lines_out: []
      sources_out:
      - S2
      min_fault_a: 489.15579488275705
      sGroup: 3
    - lines_out:
      - L23
      sources_out: []
      min_fault_a: 488.5147777970876
      sGroup: 3
    - lines_out:
      - L25
      sources_out:
      - S2
      min_fault_a: 487.3750022573731
      sGroup: 3
    - lines_out:
      - L47
      sources_out:
      - S2
      min_fault_a: 487.04198518416126
      sGroup: 3
    - lines_out:
      - L23
      sources_out:
      - S2
      min_fault_a: 485.19257983099095
      sGroup: 3
    - lines_out:
      - L56
      sources_out:
      - S8
      min_fault_a: 484.9434255482389
      sGroup: 3
    - lines_out:
      - L25
      sources_out: []
      min_fault_a: 484.9266807141054
      sGroup: 3
    - lines_out:
      - L56
      sources_out:
      - S3
      min_fault_a: 483.99689162684336
      sGroup: 3
    - lines_out:
      - L15
      sources_out:
      - S3
      min_fault_a: 480.82027023970096
      sGroup: 4
    - lines_out:
      - L15
      sources_out:
      - S2
      min_fault_a: 478.7669243631908
      sGroup: 4
    - lines_out:
      - L78
      sources_out:
      - S1
      min_fault_a: 476.81297612906434
      sGroup: 4
    - lines_out:
      - L612
      sources_out:
      - S8
      min_fault_a: 466.44141413570463
      sGroup: 4
    - lines_out:
      - L612
      sources_out:
      - S1
      min_fault_a: 465.34353822383235
      sGroup: 4
    - lines_out:
      - L78
      sources_out:
      - S6
      min_fault_a: 460.81496984518856
      sGroup: 4
    - lines_out:
      - L612
      sources_out:
      - S3
      min_fault_a: 459.6959496931003
      sGroup: 4
    - lines_out:
      - L45
      sources_out:
      - S6
      min_fault_a: 457.21439068570373
      sGroup: 4
    - lines_out:
      - L612
      sources_out:
      - S2
      min_fault_a: 457.0609540604158
      sGroup: 4
    - lines_out:
      - L612
      sources_out: []
      min_fault_a: 456.0786086820723
      sGroup: 4
    - lines_out:
      - L49
      sources_out:
      - S6
      min_fault_a: 451.0512364063043
      sGroup: 4
    - lines_out:
      - L24
      sources_out:
      - S6
      min_fault_a: 448.45338030380634
      sGroup: 4
    - lines_out:
      - L611
      sources_out:
      - S6
      min_fault_a: 446.92487273163607
      sGroup: 4
    - lines_out:
      - L1213
      sources_out:
      - S1
      min_fault_a: 444.4055653881181
      sGroup: 4
    - lines_out:
      - L1213
      sources_out:
      - S8
      min_fault_a: 442.2915323929669
      sGroup: 4
    - lines_out:
      - L34
      sources_out:
      - S6
      min_fault_a: 441.39593067112065
      sGroup: 4
    - lines_out:
      - L1213
      sources_out:
      - S3
      min_fault_a: 439.01173676740217
      sGroup: 4
    - lines_out:
      - L1011
      sources_out:
      - S6
      min_fault_a: 437.6640055022578
      sGroup: 4
    - lines_out:
      - L1213
      sources_out:
      - S2
      min_fault_a: 432.86812895689326
      sGroup: 4
    - lines_out:
      - L1213
      sources_out: []
      min_fault_a: 431.8448800237281
      sGroup: 4
    - lines_out: []
      sources_out:
      - S6
      min_fault_a: 430.7220034962011
      sGroup: 4
    - lines_out:
      - L910
      sources_out:
      - S6
      min_fault_a: 424.14660913833507
      sGroup: 4
    - lines_out:
      - L23
      sources_out:
      - S6
      min_fault_a: 423.9461854252922
      sGroup: 4
    - lines_out:
      - L25
      sources_out:
      - S6
      min_fault_a: 418.90812399600236
      sGroup: 4
    - lines_out:
      - L12
      sources_out:
      - S6
      min_fault_a: 411.86347750763605
      sGroup: 4
    - lines_out:
      - L612
      sources_out:
      - S6
      min_fault_a: 396.54953919140337
      sGroup: 5
    - lines_out:
      - L1213
      sources_out:
      - S6
      min_fault_a: 392.85023103496826
      sGroup: 5
    - lines_out:
      - L613
      sources_out:
      - S1
      min_fault_a: 382.79921699369896
      sGroup: 5
    - lines_out:
      - L613
      sources_out:
      - S8
      min_fault_a: 382.6316417171903
      sGroup: 5
    - lines_out:
      - L613
      sources_out:
      - S3
      min_fault_a: 379.982206461632
      sGroup: 5
    - lines_out:
      - L613
      sources_out:
      - S2
      min_fault_a: 374.8529770983338
      sGroup: 5
    - lines_out:
      - L613
      sources_out: []
      min_fault_a: 374.07866185116904
      sGroup: 5
    - lines_out:
      - L15
      sources_out:
      - S6
      min_fault_a: 335.3787150551277
      sGroup: 5
    - lines_out:
      - L613
      sources_out:
      - S6
      min_fault_a: 317.2209538323562
      sGroup: 6
  R136:
    relay: R136
    width_a: 37.31725653527305
    groups:
    - sGroup: 1
      lower_a: 373.1725653527305
      upper_a: 410.4898218880035
      StrVal: 373.1725653527305
      TmMult: 0.025
      curve: standard inverse/IEC
    selection: []
  R1413:
    relay: R1413
    width_a: 55.0
    groups:
    - sGroup: 1
      lower_a: 507.00347523765004
      upper_a: 562.00347523765
      StrVal: 302.03944152740786
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 2
      lower_a: 452.00347523765004
      upper_a: 507.00347523765004
      StrVal: 302.03944152740786
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 3
      lower_a: 397.00347523765004
      upper_a: 452.00347523765004
      StrVal: 302.03944152740786
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 4
      lower_a: 342.00347523765004
      upper_a: 397.00347523765004
      StrVal: 302.03944152740786
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 5
      lower_a: 287.00347523765004
      upper_a: 342.00347523765004
      StrVal: 287.00347523765004
      TmMult: 0.025
      curve: standard inverse/IEC
    selection:
    - lines_out:
      - L910
      sources_out:
      - S6
      min_fault_a: 562.00347523765
      sGroup: 1
    - lines_out:
      - L611
      sources_out:
      - S6
      min_fault_a: 552.834575502074
      sGroup: 1
    - lines_out:
      - L56
      sources_out:
      - S6
      min_fault_a: 549.9927441973495
      sGroup: 1
    - lines_out:
      - L1011
      sources_out:
      - S6
      min_fault_a: 548.4768533818831
      sGroup: 1
    - lines_out:
      - L613
      sources_out:
      - S6
      min_fault_a: 545.5579894337742
      sGroup: 1
    - lines_out:
      - L613
      sources_out:
      - S1
      min_fault_a: 521.5913688895073
      sGroup: 1
    - lines_out:
      - L613
      sources_out: []
      min_fault_a: 514.9644212480814
      sGroup: 1
    - lines_out:
      - L613
      sources_out:
      - S8
      min_fault_a: 512.4610044910023
      sGroup: 1
    - lines_out:
      - L910
      sources_out:
      - S8
      min_fault_a: 494.54317149077286
      sGroup: 2
    - lines_out:
      - L613
      sources_out:
      - S2
      min_fault_a: 493.92947690233666
      sGroup: 2
    - lines_out:
      - L78
      sources_out:
      - S6
      min_fault_a: 490.6041595785468
      sGroup: 2
    - lines_out:
      - L1011
      sources_out:
      - S8
      min_fault_a: 485.36092496685717
      sGroup: 2
    - lines_out:
      - L612
      sources_out:
      - S6
      min_fault_a: 484.9504892964161
      sGroup: 2
    - lines_out:
      - L1213
      sources_out:
      - S6
      min_fault_a: 480.8975660468391
      sGroup: 2
    - lines_out:
      - L56
      sources_out:
      - S8
      min_fault_a: 480.1796898408015
      sGroup: 2
    - lines_out:
      - L613
      sources_out:
      - S3
      min_fault_a: 478.8444391962434
      sGroup: 2
    - lines_out:
      - L611
      sources_out:
      - S8
      min_fault_a: 471.84982018187526
      sGroup: 2
    - lines_out:
      - L25
      sources_out:
      - S6
      min_fault_a: 469.8046034767948
      sGroup: 2
    - lines_out:
      - L910
      sources_out:
      - S1
      min_fault_a: 469.0594193524638
      sGroup: 2
    - lines_out:
      - L611
      sources_out: []
      min_fault_a: 468.5379862596708
      sGroup: 2
    - lines_out:
      - L910
      sources_out: []
      min_fault_a: 467.43513380265375
      sGroup: 2
    - lines_out:
      - L1011
      sources_out: []
      min_fault_a: 462.7109675089131
      sGroup: 2
    - lines_out:
      - L47
      sources_out:
      - S6
      min_fault_a: 458.4982391967236
      sGroup: 2
    - lines_out:
      - L23
      sources_out:
      - S6
      min_fault_a: 455.0125598915681
      sGroup: 2
    - lines_out:
      - L1011
      sources_out:
      - S1
      min_fault_a: 454.9931035249522
      sGroup: 2
    - lines_out: []
      sources_out:
      - S6
      min_fault_a: 452.8018832737652
      sGroup: 2
    - lines_out:
      - L79
      sources_out:
      - S6
      min_fault_a: 443.6845582840084
      sGroup: 3
    - lines_out:
      - L611
      sources_out:
      - S1
      min_fault_a: 442.12610525313767
      sGroup: 3
    - lines_out:
      - L45
      sources_out:
      - S6
      min_fault_a: 441.4775326318472
      sGroup: 3
    - lines_out:
      - L612
      sources_out:
      - S1
      min_fault_a: 439.6402702673641
      sGroup: 3
    - lines_out:
      - L612
      sources_out:
      - S8
      min_fault_a: 438.18923220632746
      sGroup: 3
    - lines_out:
      - L910
      sources_out:
      - S2
      min_fault_a: 437.153819544607
      sGroup: 3
    - lines_out:
      - L56
      sources_out: []
      min_fault_a: 433.9857479287768
      sGroup: 3
    - lines_out:
      - L612
      sources_out: []
      min_fault_a: 432.19770118489987
      sGroup: 3
    - lines_out:
      - L56
      sources_out:
      - S1
      min_fault_a: 431.7156709192172
      sGroup: 3
    - lines_out:
      - L1213
      sources_out:
      - S1
      min_fault_a: 431.08372641073413
      sGroup: 3
    - lines_out:
      - L1213
      sources_out:
      - S8
      min_fault_a: 430.60423302903376
      sGroup: 3
    - lines_out:
      - L15
      sources_out:
      - S6
      min_fault_a: 429.0843920557422
      sGroup: 3
    - lines_out:
      - L12
      sources_out:
      - S6
      min_fault_a: 425.7757032988962
      sGroup: 3
    - lines_out:
      - L1011
      sources_out:
      - S2
      min_fault_a: 425.232897289941
      sGroup: 3
    - lines_out:
      - L1213
      sources_out: []
      min_fault_a: 424.8521379265134
      sGroup: 3
    - lines_out:
      - L25
      sources_out:
      - S8
      min_fault_a: 424.37028899799424
      sGroup: 3
    - lines_out:
      - L611
      sources_out:
      - S2
      min_fault_a: 422.8076480351157
      sGroup: 3
    - lines_out:
      - L910
      sources_out:
      - S3
      min_fault_a: 422.0385781958175
      sGroup: 3
    - lines_out:
      - L45
      sources_out:
      - S1
      min_fault_a: 417.6182189237374
      sGroup: 3
    - lines_out:
      - L612
      sources_out:
      - S2
      min_fault_a: 416.1989568870392
      sGroup: 3
    - lines_out:
      - L47
      sources_out: []
      min_fault_a: 415.91190132752746
      sGroup: 3
    - lines_out:
      - L56
      sources_out:
      - S2
      min_fault_a: 414.6261482303882
      sGroup: 3
    - lines_out:
      - L24
      sources_out:
      - S6
      min_fault_a: 411.57056601470754
      sGroup: 3
    - lines_out:
      - L45
      sources_out: []
      min_fault_a: 411.19916484748103
      sGroup: 3
    - lines_out:
      - L34
      sources_out:
      - S6
      min_fault_a: 410.61377074629206
      sGroup: 3
    - lines_out:
      - L25
      sources_out:
      - S1
      min_fault_a: 409.2405922360446
      sGroup: 3
    - lines_out:
      - L23
      sources_out:
      - S8
      min_fault_a: 409.13552308401074
      sGroup: 3
    - lines_out:
      - L23
      sources_out:
      - S1
      min_fault_a: 408.6201256110282
      sGroup: 3
    - lines_out: []
      sources_out:
      - S8
      min_fault_a: 407.84029630423333
      sGroup: 3
    - lines_out:
      - L78
      sources_out: []
      min_fault_a: 407.84028041023026
      sGroup: 3
    - lines_out:
      - L78
      sources_out:
      - S8
      min_fault_a: 407.8402804102272
      sGroup: 3
    - lines_out:
      - L12
      sources_out: []
      min_fault_a: 407.26379835566985
      sGroup: 3
    - lines_out:
      - L12
      sources_out:
      - S1
      min_fault_a: 406.803541251353
      sGroup: 3
    - lines_out:
      - L15
      sources_out:
      - S1
      min_fault_a: 406.80039432875776
      sGroup: 3
    - lines_out:
      - L47
      sources_out:
      - S1
      min_fault_a: 406.6968181026925
      sGroup: 3
    - lines_out:
      - L23
      sources_out: []
      min_fault_a: 406.6642800116554
      sGroup: 3
    - lines_out:
      - L1011
      sources_out:
      - S3
      min_fault_a: 406.18455596941243
      sGroup: 3
    - lines_out: []
      sources_out:
      - S1
      min_fault_a: 405.55858786530035
      sGroup: 3
    - lines_out:
      - L1213
      sources_out:
      - S2
      min_fault_a: 405.3485879793829
      sGroup: 3
    - lines_out:
      - L612
      sources_out:
      - S3
      min_fault_a: 404.2138477862168
      sGroup: 3
    - lines_out:
      - L25
      sources_out: []
      min_fault_a: 403.5807862451782
      sGroup: 3
    - lines_out:
      - L47
      sources_out:
      - S2
      min_fault_a: 402.2984518382109
      sGroup: 3
    - lines_out: []
      sources_out: []
      min_fault_a: 401.9563872635814
      sGroup: 3
    - lines_out:
      - L611
      sources_out:
      - S3
      min_fault_a: 400.3048720411397
      sGroup: 3
    - lines_out:
      - L56
      sources_out:
      - S3
      min_fault_a: 396.87852757110903
      sGroup: 4
    - lines_out:
      - L15
      sources_out: []
      min_fault_a: 395.4868236905731
      sGroup: 4
    - lines_out:
      - L45
      sources_out:
      - S8
      min_fault_a: 395.4015758065758
      sGroup: 4
    - lines_out:
      - L49
      sources_out:
      - S6
      min_fault_a: 394.21009763305267
      sGroup: 4
    - lines_out:
      - L1213
      sources_out:
      - S3
      min_fault_a: 393.37697450425804
      sGroup: 4
    - lines_out:
      - L23
      sources_out:
      - S2
      min_fault_a: 391.1767757882771
      sGroup: 4
    - lines_out:
      - L45
      sources_out:
      - S2
      min_fault_a: 391.08695300916173
      sGroup: 4
    - lines_out:
      - L24
      sources_out:
      - S1
      min_fault_a: 390.5977907220696
      sGroup: 4
    - lines_out:
      - L25
      sources_out:
      - S2
      min_fault_a: 387.7845452435042
      sGroup: 4
    - lines_out: []
      sources_out:
      - S2
      min_fault_a: 386.05374734549093
      sGroup: 4
    - lines_out:
      - L47
      sources_out:
      - S3
      min_fault_a: 385.8409131356866
      sGroup: 4
    - lines_out:
      - L12
      sources_out:
      - S8
      min_fault_a: 385.1076351947782
      sGroup: 4
    - lines_out:
      - L34
      sources_out:
      - S1
      min_fault_a: 383.6053374260399
      sGroup: 4
    - lines_out:
      - L24
      sources_out: []
      min_fault_a: 383.43107279304246
      sGroup: 4
    - lines_out:
      - L78
      sources_out:
      - S2
      min_fault_a: 382.0885707637235
      sGroup: 4
    - lines_out:
      - L15
      sources_out:
      - S2
      min_fault_a: 378.7963717839757
      sGroup: 4
    - lines_out:
      - L34
      sources_out: []
      min_fault_a: 377.82227487441514
      sGroup: 4
    - lines_out:
      - L79
      sources_out: []
      min_fault_a: 377.100026218026
      sGroup: 4
    - lines_out:
      - L24
      sources_out:
      - S2
      min_fault_a: 375.87400655183626
      sGroup: 4
    - lines_out:
      - L12
      sources_out:
      - S2
      min_fault_a: 373.78806779439714
      sGroup: 4
    - lines_out:
      - L25
      sources_out:
      - S3
      min_fault_a: 372.43648360467307
      sGroup: 4
    - lines_out: []
      sources_out:
      - S3
      min_fault_a: 370.62476846492405
      sGroup: 4
    - lines_out:
      - L45
      sources_out:
      - S3
      min_fault_a: 370.30395280524215
      sGroup: 4
    - lines_out:
      - L47
      sources_out:
      - S8
      min_fault_a: 369.15857722888757
      sGroup: 4
    - lines_out:
      - L15
      sources_out:
      - S3
      min_fault_a: 367.15903855088607
      sGroup: 4
    - lines_out:
      - L15
      sources_out:
      - S8
      min_fault_a: 365.4227543538737
      sGroup: 4
    - lines_out:
      - L34
      sources_out:
      - S3
      min_fault_a: 363.04201971210347
      sGroup: 4
    - lines_out:
      - L23
      sources_out:
      - S3
      min_fault_a: 362.94571258595676
      sGroup: 4
    - lines_out:
      - L49
      sources_out:
      - S1
      min_fault_a: 362.6501600909991
      sGroup: 4
    - lines_out:
      - L34
      sources_out:
      - S2
      min_fault_a: 362.4938313521055
      sGroup: 4
    - lines_out:
      - L79
      sources_out:
      - S2
      min_fault_a: 361.82202192932385
      sGroup: 4
    - lines_out:
      - L12
      sources_out:
      - S3
      min_fault_a: 360.35627260775703
      sGroup: 4
    - lines_out:
      - L24
      sources_out:
      - S8
      min_fault_a: 356.9121421605984
      sGroup: 4
    - lines_out:
      - L49
      sources_out: []
      min_fault_a: 355.189633908265
      sGroup: 4
    - lines_out:
      - L49
      sources_out:
      - S8
      min_fault_a: 353.2223406853117
      sGroup: 4
    - lines_out:
      - L24
      sources_out:
      - S3
      min_fault_a: 351.9569815637409
      sGroup: 4
    - lines_out:
      - L34
      sources_out:
      - S8
      min_fault_a: 350.4493800876409
      sGroup: 4
    - lines_out:
      - L79
      sources_out:
      - S1
      min_fault_a: 345.2078096060391
      sGroup: 4
    - lines_out:
      - L49
      sources_out:
      - S2
      min_fault_a: 345.1842054651036
      sGroup: 4
    - lines_out:
      - L79
      sources_out:
      - S8
      min_fault_a: 345.07934259018896
      sGroup: 4
    - lines_out:
      - L79
      sources_out:
      - S3
      min_fault_a: 339.2698768867159
      sGroup: 5
    - lines_out:
      - L78
      sources_out:
      - S1
      min_fault_a: 338.8188928376198
      sGroup: 5
    - lines_out:
      - L78
      sources_out:
      - S3
      min_fault_a: 338.26415156119816
      sGroup: 5
    - lines_out:
      - L49
      sources_out:
      - S3
      min_fault_a: 332.0101438075631
      sGroup: 5
  R149:
    relay: R149
    width_a: 45.0
    groups:
    - sGroup: 1
      lower_a: 445.46523690213024
      upper_a: 490.46523690213024
      StrVal: 368.7695991532994
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 2
      lower_a: 400.46523690213024
      upper_a: 445.46523690213024
      StrVal: 368.7695991532994
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 3
      lower_a: 355.46523690213024
      upper_a: 400.46523690213024
      StrVal: 355.46523690213024
      TmMult: 0.025
      curve: standard inverse/IEC
    selection:
    - lines_out:
      - L611
      sources_out:
      - S8
      min_fault_a: 490.46523690213024
      sGroup: 1
    - lines_out:
      - L611
      sources_out:
      - S3
      min_fault_a: 486.4810597723533
      sGroup: 1
    - lines_out:
      - L611
      sources_out:
      - S1
      min_fault_a: 479.4093977894322
      sGroup: 1
    - lines_out:
      - L611
      sources_out:
      - S2
      min_fault_a: 473.3922769991457
      sGroup: 1
    - lines_out:
      - L611
      sources_out: []
      min_fault_a: 471.8451005338212
      sGroup: 1
    - lines_out:
      - L1011
      sources_out:
      - S8
      min_fault_a: 459.82822833593565
      sGroup: 1
    - lines_out:
      - L1011
      sources_out:
      - S3
      min_fault_a: 455.75282301267646
      sGroup: 1
    - lines_out:
      - L1011
      sources_out:
      - S1
      min_fault_a: 447.6640276156711
      sGroup: 1
    - lines_out:
      - L1011
      sources_out:
      - S2
      min_fault_a: 442.3271537030118
      sGroup: 2
    - lines_out:
      - L1011
      sources_out: []
      min_fault_a: 441.7034563712586
      sGroup: 2
    - lines_out:
      - L910
      sources_out:
      - S8
      min_fault_a: 417.23985901541846
      sGroup: 2
    - lines_out:
      - L910
      sources_out:
      - S3
      min_fault_a: 413.17529368816525
      sGroup: 2
    - lines_out:
      - L910
      sources_out:
      - S1
      min_fault_a: 404.24662571802577
      sGroup: 2
    - lines_out:
      - L910
      sources_out: []
      min_fault_a: 399.42603456677426
      sGroup: 3
    - lines_out:
      - L910
      sources_out:
      - S2
      min_fault_a: 399.40520718213713
      sGroup: 3
  R15:
    relay: R15
    width_a: 115.0
    groups:
    - sGroup: 1
      lower_a: 1084.113235669597
      upper_a: 1199.113235669597
      StrVal: 542.0566178347985
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 2
      lower_a: 969.1132356695971
      upper_a: 1084.113235669597
      StrVal: 485.7758230803534
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 3
      lower_a: 854.1132356695971
      upper_a: 969.1132356695971
      StrVal: 485.7758230803534
      TmMult: 0.025
      curve: standard inverse/IEC
    selection:
    - lines_out:
      - L12
      sources_out:
      - S6
      min_fault_a: 1199.113235669597
      sGroup: 1
    - lines_out:
      - L25
      sources_out:
      - S6
      min_fault_a: 1166.6364896278867
      sGroup: 1
    - lines_out:
      - L12
      sources_out:
      - S3
      min_fault_a: 1146.1650022135284
      sGroup: 1
    - lines_out:
      - L45
      sources_out:
      - S6
      min_fault_a: 1114.270855093278
      sGroup: 1
    - lines_out:
      - L78
      sources_out:
      - S6
      min_fault_a: 1112.6195539810408
      sGroup: 1
    - lines_out:
      - L34
      sources_out:
      - S6
      min_fault_a: 1109.8719008980183
      sGroup: 1
    - lines_out:
      - L12
      sources_out:
      - S2
      min_fault_a: 1101.1996509564815
      sGroup: 1
    - lines_out:
      - L24
      sources_out:
      - S6
      min_fault_a: 1100.8728913651526
      sGroup: 1
    - lines_out:
      - L79
      sources_out:
      - S6
      min_fault_a: 1095.0846569588728
      sGroup: 1
    - lines_out:
      - L914
      sources_out:
      - S6
      min_fault_a: 1092.1403427200191
      sGroup: 1
    - lines_out:
      - L910
      sources_out:
      - S6
      min_fault_a: 1091.6185135187436
      sGroup: 1
    - lines_out:
      - L1314
      sources_out:
      - S6
      min_fault_a: 1090.1062008519973
      sGroup: 1
    - lines_out:
      - L1011
      sources_out:
      - S6
      min_fault_a: 1089.3384406497476
      sGroup: 1
    - lines_out:
      - L49
      sources_out:
      - S6
      min_fault_a: 1088.7141565129657
      sGroup: 1
    - lines_out:
      - L1213
      sources_out:
      - S6
      min_fault_a: 1086.959521614367
      sGroup: 1
    - lines_out: []
      sources_out:
      - S6
      min_fault_a: 1086.6210317510204
      sGroup: 1
    - lines_out:
      - L613
      sources_out:
      - S6
      min_fault_a: 1086.1259225578895
      sGroup: 1
    - lines_out:
      - L612
      sources_out:
      - S6
      min_fault_a: 1086.0281278328312
      sGroup: 1
    - lines_out:
      - L25
      sources_out:
      - S3
      min_fault_a: 1085.6848507106088
      sGroup: 1
    - lines_out:
      - L47
      sources_out:
      - S6
      min_fault_a: 1085.5382075598109
      sGroup: 1
    - lines_out:
      - L611
      sources_out:
      - S6
      min_fault_a: 1085.0690639771658
      sGroup: 1
    - lines_out:
      - L23
      sources_out:
      - S6
      min_fault_a: 1071.600988021793
      sGroup: 2
    - lines_out:
      - L56
      sources_out:
      - S6
      min_fault_a: 1068.582970750459
      sGroup: 2
    - lines_out:
      - L78
      sources_out:
      - S2
      min_fault_a: 1061.5290901333863
      sGroup: 2
    - lines_out:
      - L78
      sources_out:
      - S3
      min_fault_a: 1060.8623345742521
      sGroup: 2
    - lines_out:
      - L25
      sources_out:
      - S8
      min_fault_a: 1056.71607559215
      sGroup: 2
    - lines_out:
      - L45
      sources_out:
      - S3
      min_fault_a: 1053.5688073928582
      sGroup: 2
    - lines_out:
      - L25
      sources_out:
      - S2
      min_fault_a: 1050.981392994204
      sGroup: 2
    - lines_out:
      - L12
      sources_out:
      - S8
      min_fault_a: 1045.1394807117176
      sGroup: 2
    - lines_out:
      - L24
      sources_out:
      - S3
      min_fault_a: 1039.3883266370362
      sGroup: 2
    - lines_out:
      - L34
      sources_out:
      - S2
      min_fault_a: 1038.457380820649
      sGroup: 2
    - lines_out:
      - L23
      sources_out:
      - S3
      min_fault_a: 1038.4478664536466
      sGroup: 2
    - lines_out:
      - L56
      sources_out:
      - S3
      min_fault_a: 1037.6189711553843
      sGroup: 2
    - lines_out:
      - L79
      sources_out:
      - S3
      min_fault_a: 1036.7981260776535
      sGroup: 2
    - lines_out:
      - L910
      sources_out:
      - S3
      min_fault_a: 1034.1022806363371
      sGroup: 2
    - lines_out:
      - L45
      sources_out:
      - S2
      min_fault_a: 1033.924111087618
      sGroup: 2
    - lines_out:
      - L914
      sources_out:
      - S3
      min_fault_a: 1033.903008840035
      sGroup: 2
    - lines_out: []
      sources_out:
      - S3
      min_fault_a: 1033.6949313046937
      sGroup: 2
    - lines_out:
      - L1213
      sources_out:
      - S3
      min_fault_a: 1033.5603168820494
      sGroup: 2
    - lines_out:
      - L34
      sources_out:
      - S3
      min_fault_a: 1032.8911168162042
      sGroup: 2
    - lines_out:
      - L612
      sources_out:
      - S3
      min_fault_a: 1032.6467072009107
      sGroup: 2
    - lines_out:
      - L1011
      sources_out:
      - S3
      min_fault_a: 1032.5149585714448
      sGroup: 2
    - lines_out:
      - L613
      sources_out:
      - S3
      min_fault_a: 1032.2807776988175
      sGroup: 2
    - lines_out:
      - L1314
      sources_out:
      - S3
      min_fault_a: 1032.1619629989257
      sGroup: 2
    - lines_out:
      - L49
      sources_out:
      - S3
      min_fault_a: 1032.1154414614803
      sGroup: 2
    - lines_out:
      - L611
      sources_out:
      - S3
      min_fault_a: 1028.7790506307927
      sGroup: 2
    - lines_out:
      - L56
      sources_out:
      - S2
      min_fault_a: 1027.515218318269
      sGroup: 2
    - lines_out:
      - L24
      sources_out:
      - S2
      min_fault_a: 1027.034797810546
      sGroup: 2
    - lines_out:
      - L47
      sources_out:
      - S3
      min_fault_a: 1026.481762991615
      sGroup: 2
    - lines_out:
      - L34
      sources_out:
      - S8
      min_fault_a: 1026.0115249175071
      sGroup: 2
    - lines_out:
      - L79
      sources_out:
      - S2
      min_fault_a: 1025.5056771876837
      sGroup: 2
    - lines_out:
      - L910
      sources_out:
      - S2
      min_fault_a: 1023.3063804123996
      sGroup: 2
    - lines_out:
      - L914
      sources_out:
      - S2
      min_fault_a: 1022.9534079666042
      sGroup: 2
    - lines_out: []
      sources_out:
      - S2
      min_fault_a: 1022.2620786401536
      sGroup: 2
    - lines_out:
      - L1213
      sources_out:
      - S2
      min_fault_a: 1022.1318893036957
      sGroup: 2
    - lines_out:
      - L49
      sources_out:
      - S2
      min_fault_a: 1022.1007198266766
      sGroup: 2
    - lines_out:
      - L612
      sources_out:
      - S2
      min_fault_a: 1021.3235944642613
      sGroup: 2
    - lines_out:
      - L1011
      sources_out:
      - S2
      min_fault_a: 1020.9876979503643
      sGroup: 2
    - lines_out:
      - L613
      sources_out:
      - S2
      min_fault_a: 1020.7377026731968
      sGroup: 2
    - lines_out:
      - L1314
      sources_out:
      - S2
      min_fault_a: 1020.722711202013
      sGroup: 2
    - lines_out:
      - L45
      sources_out:
      - S8
      min_fault_a: 1019.5864913283793
      sGroup: 2
    - lines_out:
      - L47
      sources_out:
      - S2
      min_fault_a: 1018.3880062560393
      sGroup: 2
    - lines_out:
      - L24
      sources_out:
      - S8
      min_fault_a: 1018.1681234674163
      sGroup: 2
    - lines_out:
      - L611
      sources_out:
      - S2
      min_fault_a: 1016.8679774432078
      sGroup: 2
    - lines_out:
      - L23
      sources_out:
      - S2
      min_fault_a: 1016.2947783262376
      sGroup: 2
    - lines_out:
      - L79
      sources_out:
      - S8
      min_fault_a: 1009.3205735456357
      sGroup: 2
    - lines_out:
      - L56
      sources_out:
      - S8
      min_fault_a: 1008.429391561795
      sGroup: 2
    - lines_out:
      - L25
      sources_out: []
      min_fault_a: 1008.4167953125485
      sGroup: 2
    - lines_out:
      - L910
      sources_out:
      - S8
      min_fault_a: 1008.3951931447265
      sGroup: 2
    - lines_out:
      - L49
      sources_out:
      - S8
      min_fault_a: 1008.2787124583327
      sGroup: 2
    - lines_out:
      - L914
      sources_out:
      - S8
      min_fault_a: 1007.9633325046009
      sGroup: 2
    - lines_out: []
      sources_out:
      - S8
      min_fault_a: 1007.7147252117334
      sGroup: 2
    - lines_out:
      - L78
      sources_out:
      - S8
      min_fault_a: 1007.7147076057182
      sGroup: 2
    - lines_out:
      - L78
      sources_out: []
      min_fault_a: 1007.7147076057129
      sGroup: 2
    - lines_out:
      - L47
      sources_out:
      - S8
      min_fault_a: 1007.6327051180253
      sGroup: 2
    - lines_out:
      - L1213
      sources_out:
      - S8
      min_fault_a: 1007.546465926189
      sGroup: 2
    - lines_out:
      - L612
      sources_out:
      - S8
      min_fault_a: 1006.574081134719
      sGroup: 2
    - lines_out:
      - L613
      sources_out:
      - S8
      min_fault_a: 1005.9162637127035
      sGroup: 2
    - lines_out:
      - L1011
      sources_out:
      - S8
      min_fault_a: 1005.9089586005867
      sGroup: 2
    - lines_out:
      - L1314
      sources_out:
      - S8
      min_fault_a: 1005.526210104775
      sGroup: 2
    - lines_out:
      - L611
      sources_out:
      - S8
      min_fault_a: 1001.7718834299333
      sGroup: 2
    - lines_out:
      - L23
      sources_out:
      - S8
      min_fault_a: 999.1348343589044
      sGroup: 2
    - lines_out:
      - L45
      sources_out: []
      min_fault_a: 978.3443510197701
      sGroup: 2
    - lines_out:
      - L34
      sources_out: []
      min_fault_a: 977.0903300528349
      sGroup: 2
    - lines_out:
      - L24
      sources_out: []
      min_fault_a: 967.9677396181484
      sGroup: 3
    - lines_out:
      - L56
      sources_out: []
      min_fault_a: 967.1598254925311
      sGroup: 3
    - lines_out:
      - L79
      sources_out: []
      min_fault_a: 965.7236886150894
      sGroup: 3
    - lines_out:
      - L910
      sources_out: []
      min_fault_a: 963.777365862128
      sGroup: 3
    - lines_out:
      - L914
      sources_out: []
      min_fault_a: 963.4452829151509
      sGroup: 3
    - lines_out:
      - L49
      sources_out: []
      min_fault_a: 962.8878583911846
      sGroup: 3
    - lines_out: []
      sources_out: []
      min_fault_a: 962.4432025110157
      sGroup: 3
    - lines_out:
      - L1213
      sources_out: []
      min_fault_a: 962.3266093569686
      sGroup: 3
    - lines_out:
      - L612
      sources_out: []
      min_fault_a: 961.3343181687716
      sGroup: 3
    - lines_out:
      - L1011
      sources_out: []
      min_fault_a: 961.1250792930261
      sGroup: 3
    - lines_out:
      - L1314
      sources_out: []
      min_fault_a: 960.8265468189626
      sGroup: 3
    - lines_out:
      - L613
      sources_out: []
      min_fault_a: 960.7410045879254
      sGroup: 3
    - lines_out:
      - L47
      sources_out: []
      min_fault_a: 960.581668199085
      sGroup: 3
    - lines_out:
      - L12
      sources_out: []
      min_fault_a: 960.5422985532018
      sGroup: 3
    - lines_out:
      - L611
      sources_out: []
      min_fault_a: 956.8291672804979
      sGroup: 3
    - lines_out:
      - L23
      sources_out: []
      min_fault_a: 954.54682590611
      sGroup: 3
  R21:
    relay: R21
    width_a: 60.0
    groups:
    - sGroup: 1
      lower_a: 572.8982404274727
      upper_a: 632.8982404274727
      StrVal: 452.01674913967054
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 2
      lower_a: 452.89824042747273
      upper_a: 512.8982404274727
      StrVal: 452.01674913967054
      TmMult: 0.025
      curve: standard inverse/IEC
    selection:
    - lines_out:
      - L15
      sources_out: []
      min_fault_a: 632.8982404274727
      sGroup: 1
    - lines_out:
      - L15
      sources_out:
      - S1
      min_fault_a: 621.0256870529224
      sGroup: 1
    - lines_out:
      - L15
      sources_out:
      - S8
      min_fault_a: 512.5298324370112
      sGroup: 2
    - lines_out:
      - L15
      sources_out:
      - S2
      min_fault_a: 484.7075869435469
      sGroup: 2
  R23:
    relay: R23
    width_a: 80.0
    groups:
    - sGroup: 1
      lower_a: 732.2076222708099
      upper_a: 812.2076222708099
      StrVal: 366.10381113540495
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 2
      lower_a: 652.2076222708099
      upper_a: 732.2076222708099
      StrVal: 326.10381113540495
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 3
      lower_a: 572.2076222708099
      upper_a: 652.2076222708099
      StrVal: 324.66787752148826
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 4
      lower_a: 492.2076222708099
      upper_a: 572.2076222708099
      StrVal: 324.66787752148826
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 5
      lower_a: 412.2076222708099
      upper_a: 492.2076222708099
      StrVal: 324.66787752148826
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 6
      lower_a: 332.2076222708099
      upper_a: 412.2076222708099
      StrVal: 324.66787752148826
      TmMult: 0.025
      curve: standard inverse/IEC
    selection:
    - lines_out:
      - L34
      sources_out:
      - S3
      min_fault_a: 812.2076222708099
      sGroup: 1
    - lines_out:
      - L24
      sources_out:
      - S3
      min_fault_a: 660.8318198988787
      sGroup: 2
    - lines_out:
      - L47
      sources_out:
      - S3
      min_fault_a: 628.3336269972825
      sGroup: 3
    - lines_out:
      - L78
      sources_out:
      - S3
      min_fault_a: 628.2392121932645
      sGroup: 3
    - lines_out:
      - L45
      sources_out:
      - S3
      min_fault_a: 626.7666103741522
      sGroup: 3
    - lines_out:
      - L611
      sources_out:
      - S3
      min_fault_a: 623.8496230334274
      sGroup: 3
    - lines_out:
      - L613
      sources_out:
      - S3
      min_fault_a: 619.5610250806136
      sGroup: 3
    - lines_out: []
      sources_out:
      - S3
      min_fault_a: 618.9905301819464
      sGroup: 3
    - lines_out:
      - L612
      sources_out:
      - S3
      min_fault_a: 618.9201975095239
      sGroup: 3
    - lines_out:
      - L1213
      sources_out:
      - S3
      min_fault_a: 618.0954304028821
      sGroup: 3
    - lines_out:
      - L1011
      sources_out:
      - S3
      min_fault_a: 617.126067750248
      sGroup: 3
    - lines_out:
      - L1314
      sources_out:
      - S3
      min_fault_a: 616.5275012420309
      sGroup: 3
    - lines_out:
      - L49
      sources_out:
      - S3
      min_fault_a: 614.1331143558303
      sGroup: 3
    - lines_out:
      - L79
      sources_out:
      - S3
      min_fault_a: 608.7608535705306
      sGroup: 3
    - lines_out:
      - L914
      sources_out:
      - S3
      min_fault_a: 606.2018471310606
      sGroup: 3
    - lines_out:
      - L56
      sources_out:
      - S3
      min_fault_a: 606.0075726502749
      sGroup: 3
    - lines_out:
      - L910
      sources_out:
      - S3
      min_fault_a: 604.3478696394569
      sGroup: 3
    - lines_out:
      - L34
      sources_out: []
      min_fault_a: 593.1349095730217
      sGroup: 3
    - lines_out:
      - L25
      sources_out:
      - S3
      min_fault_a: 581.1819067434647
      sGroup: 3
    - lines_out:
      - L34
      sources_out:
      - S8
      min_fault_a: 580.4438297957157
      sGroup: 3
    - lines_out:
      - L15
      sources_out:
      - S3
      min_fault_a: 576.4835207297667
      sGroup: 3
    - lines_out:
      - L34
      sources_out:
      - S6
      min_fault_a: 569.0942666455044
      sGroup: 4
    - lines_out:
      - L34
      sources_out:
      - S2
      min_fault_a: 561.7155481147151
      sGroup: 4
    - lines_out:
      - L24
      sources_out:
      - S6
      min_fault_a: 558.5336638852267
      sGroup: 4
    - lines_out:
      - L24
      sources_out:
      - S2
      min_fault_a: 549.7356600152631
      sGroup: 4
    - lines_out:
      - L611
      sources_out:
      - S2
      min_fault_a: 548.0688581838452
      sGroup: 4
    - lines_out:
      - L45
      sources_out:
      - S2
      min_fault_a: 547.4345931139062
      sGroup: 4
    - lines_out:
      - L1314
      sources_out:
      - S2
      min_fault_a: 543.9266968984005
      sGroup: 4
    - lines_out:
      - L613
      sources_out:
      - S2
      min_fault_a: 543.6425394185218
      sGroup: 4
    - lines_out:
      - L1011
      sources_out:
      - S2
      min_fault_a: 543.5957863970475
      sGroup: 4
    - lines_out:
      - L24
      sources_out:
      - S8
      min_fault_a: 542.7191720239656
      sGroup: 4
    - lines_out:
      - L612
      sources_out:
      - S2
      min_fault_a: 542.5111158185439
      sGroup: 4
    - lines_out:
      - L1213
      sources_out:
      - S2
      min_fault_a: 542.0822406755267
      sGroup: 4
    - lines_out: []
      sources_out:
      - S2
      min_fault_a: 541.9321294239123
      sGroup: 4
    - lines_out:
      - L914
      sources_out:
      - S2
      min_fault_a: 538.2596875262919
      sGroup: 4
    - lines_out:
      - L910
      sources_out:
      - S2
      min_fault_a: 537.1299798054134
      sGroup: 4
    - lines_out:
      - L49
      sources_out:
      - S2
      min_fault_a: 534.6807752356174
      sGroup: 4
    - lines_out:
      - L56
      sources_out:
      - S2
      min_fault_a: 534.3909643172877
      sGroup: 4
    - lines_out:
      - L78
      sources_out:
      - S2
      min_fault_a: 532.5487699135857
      sGroup: 4
    - lines_out:
      - L24
      sources_out: []
      min_fault_a: 530.6584522349448
      sGroup: 4
    - lines_out:
      - L47
      sources_out:
      - S2
      min_fault_a: 527.604127023867
      sGroup: 4
    - lines_out:
      - L611
      sources_out:
      - S8
      min_fault_a: 516.2273176258664
      sGroup: 4
    - lines_out:
      - L45
      sources_out:
      - S8
      min_fault_a: 515.2805144009668
      sGroup: 4
    - lines_out:
      - L1314
      sources_out:
      - S8
      min_fault_a: 510.7144604289873
      sGroup: 4
    - lines_out:
      - L1011
      sources_out:
      - S8
      min_fault_a: 510.4349867377024
      sGroup: 4
    - lines_out:
      - L47
      sources_out:
      - S8
      min_fault_a: 510.2896080153946
      sGroup: 4
    - lines_out:
      - L613
      sources_out:
      - S8
      min_fault_a: 509.8295738419533
      sGroup: 4
    - lines_out:
      - L78
      sources_out:
      - S6
      min_fault_a: 508.64381212125426
      sGroup: 4
    - lines_out:
      - L56
      sources_out:
      - S6
      min_fault_a: 508.5389226322574
      sGroup: 4
    - lines_out:
      - L47
      sources_out:
      - S6
      min_fault_a: 508.51287320500734
      sGroup: 4
    - lines_out:
      - L1213
      sources_out:
      - S8
      min_fault_a: 507.92458416047697
      sGroup: 4
    - lines_out:
      - L612
      sources_out:
      - S8
      min_fault_a: 507.52512907579165
      sGroup: 4
    - lines_out: []
      sources_out:
      - S8
      min_fault_a: 507.5219798308733
      sGroup: 4
    - lines_out:
      - L78
      sources_out:
      - S8
      min_fault_a: 507.5219668736459
      sGroup: 4
    - lines_out:
      - L78
      sources_out: []
      min_fault_a: 507.52196687364386
      sGroup: 4
    - lines_out:
      - L79
      sources_out:
      - S2
      min_fault_a: 507.30854664598195
      sGroup: 4
    - lines_out:
      - L47
      sources_out: []
      min_fault_a: 506.2345794923747
      sGroup: 4
    - lines_out:
      - L15
      sources_out:
      - S2
      min_fault_a: 504.4886938531916
      sGroup: 4
    - lines_out:
      - L611
      sources_out: []
      min_fault_a: 503.540429089067
      sGroup: 4
    - lines_out:
      - L56
      sources_out:
      - S8
      min_fault_a: 502.08409266803795
      sGroup: 4
    - lines_out:
      - L45
      sources_out:
      - S6
      min_fault_a: 501.99042774257515
      sGroup: 4
    - lines_out:
      - L49
      sources_out:
      - S8
      min_fault_a: 501.59733098198797
      sGroup: 4
    - lines_out:
      - L914
      sources_out:
      - S8
      min_fault_a: 500.97389337138895
      sGroup: 4
    - lines_out:
      - L613
      sources_out: []
      min_fault_a: 499.8906160159654
      sGroup: 4
    - lines_out:
      - L910
      sources_out:
      - S8
      min_fault_a: 498.7834960603237
      sGroup: 4
    - lines_out:
      - L1213
      sources_out: []
      min_fault_a: 498.5198532758346
      sGroup: 4
    - lines_out:
      - L45
      sources_out: []
      min_fault_a: 498.35346639819346
      sGroup: 4
    - lines_out: []
      sources_out: []
      min_fault_a: 498.2286235615903
      sGroup: 4
    - lines_out:
      - L612
      sources_out: []
      min_fault_a: 498.18402291393727
      sGroup: 4
    - lines_out:
      - L1011
      sources_out: []
      min_fault_a: 495.4380254059263
      sGroup: 4
    - lines_out:
      - L611
      sources_out:
      - S6
      min_fault_a: 495.1340217468509
      sGroup: 4
    - lines_out:
      - L49
      sources_out: []
      min_fault_a: 494.75702107559664
      sGroup: 4
    - lines_out:
      - L1314
      sources_out: []
      min_fault_a: 494.61515183661953
      sGroup: 4
    - lines_out:
      - L25
      sources_out:
      - S2
      min_fault_a: 494.1610531762288
      sGroup: 4
    - lines_out:
      - L613
      sources_out:
      - S6
      min_fault_a: 494.06450366793166
      sGroup: 4
    - lines_out:
      - L79
      sources_out:
      - S8
      min_fault_a: 493.6548738063207
      sGroup: 4
    - lines_out: []
      sources_out:
      - S6
      min_fault_a: 493.1784762879962
      sGroup: 4
    - lines_out:
      - L1213
      sources_out:
      - S6
      min_fault_a: 493.1474184546908
      sGroup: 4
    - lines_out:
      - L612
      sources_out:
      - S6
      min_fault_a: 492.04405673671715
      sGroup: 5
    - lines_out:
      - L1011
      sources_out:
      - S6
      min_fault_a: 491.63476804889467
      sGroup: 5
    - lines_out:
      - L1314
      sources_out:
      - S6
      min_fault_a: 491.57977214255993
      sGroup: 5
    - lines_out:
      - L79
      sources_out:
      - S6
      min_fault_a: 487.1794722379595
      sGroup: 5
    - lines_out:
      - L79
      sources_out: []
      min_fault_a: 487.0958228745872
      sGroup: 5
    - lines_out:
      - L49
      sources_out:
      - S6
      min_fault_a: 485.84771151688767
      sGroup: 5
    - lines_out:
      - L914
      sources_out: []
      min_fault_a: 484.2258211672089
      sGroup: 5
    - lines_out:
      - L914
      sources_out:
      - S6
      min_fault_a: 483.25875738614695
      sGroup: 5
    - lines_out:
      - L910
      sources_out: []
      min_fault_a: 482.62048354710845
      sGroup: 5
    - lines_out:
      - L910
      sources_out:
      - S6
      min_fault_a: 482.3855857631162
      sGroup: 5
    - lines_out:
      - L56
      sources_out: []
      min_fault_a: 482.2712812783173
      sGroup: 5
    - lines_out:
      - L25
      sources_out: []
      min_fault_a: 475.80091395441264
      sGroup: 5
    - lines_out:
      - L25
      sources_out:
      - S8
      min_fault_a: 468.1953019752194
      sGroup: 5
    - lines_out:
      - L25
      sources_out:
      - S6
      min_fault_a: 467.09004096421376
      sGroup: 5
    - lines_out:
      - L15
      sources_out:
      - S8
      min_fault_a: 464.5400980738532
      sGroup: 5
    - lines_out:
      - L15
      sources_out:
      - S6
      min_fault_a: 453.56261840315864
      sGroup: 5
    - lines_out:
      - L15
      sources_out: []
      min_fault_a: 453.487991106957
      sGroup: 5
    - lines_out:
      - L12
      sources_out:
      - S3
      min_fault_a: 391.9285699548776
      sGroup: 6
    - lines_out:
      - L12
      sources_out:
      - S2
      min_fault_a: 357.7344192500746
      sGroup: 6
    - lines_out:
      - L34
      sources_out:
      - S1
      min_fault_a: 352.8677163307867
      sGroup: 6
  R24:
    relay: R24
    width_a: 60.0
    groups:
    - sGroup: 1
      lower_a: 582.5770841079974
      upper_a: 642.5770841079974
      StrVal: 385.03396558088906
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 2
      lower_a: 522.5770841079974
      upper_a: 582.5770841079974
      StrVal: 385.03396558088906
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 3
      lower_a: 462.5770841079974
      upper_a: 522.5770841079974
      StrVal: 385.03396558088906
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 4
      lower_a: 402.5770841079974
      upper_a: 462.5770841079974
      StrVal: 385.03396558088906
      TmMult: 0.025
      curve: standard inverse/IEC
    selection:
    - lines_out:
      - L34
      sources_out:
      - S6
      min_fault_a: 642.5770841079974
      sGroup: 1
    - lines_out:
      - L34
      sources_out:
      - S8
      min_fault_a: 614.4057802222977
      sGroup: 1
    - lines_out:
      - L34
      sources_out:
      - S2
      min_fault_a: 608.833931912534
      sGroup: 1
    - lines_out:
      - L34
      sources_out: []
      min_fault_a: 575.8346557637121
      sGroup: 2
    - lines_out:
      - L23
      sources_out:
      - S3
      min_fault_a: 561.543212320668
      sGroup: 2
    - lines_out:
      - L45
      sources_out:
      - S6
      min_fault_a: 560.1225679021139
      sGroup: 2
    - lines_out:
      - L56
      sources_out:
      - S6
      min_fault_a: 543.7110301763407
      sGroup: 2
    - lines_out:
      - L23
      sources_out:
      - S6
      min_fault_a: 539.5932499229954
      sGroup: 2
    - lines_out:
      - L45
      sources_out:
      - S8
      min_fault_a: 535.5888094418484
      sGroup: 2
    - lines_out:
      - L78
      sources_out:
      - S6
      min_fault_a: 531.7108890506397
      sGroup: 2
    - lines_out:
      - L45
      sources_out:
      - S3
      min_fault_a: 529.6037514026445
      sGroup: 2
    - lines_out:
      - L34
      sources_out:
      - S3
      min_fault_a: 515.3839943008575
      sGroup: 3
    - lines_out:
      - L23
      sources_out:
      - S8
      min_fault_a: 510.5472003077094
      sGroup: 3
    - lines_out:
      - L611
      sources_out:
      - S6
      min_fault_a: 506.7284361684548
      sGroup: 3
    - lines_out:
      - L47
      sources_out:
      - S6
      min_fault_a: 506.53004494765776
      sGroup: 3
    - lines_out:
      - L45
      sources_out:
      - S2
      min_fault_a: 506.1843308210229
      sGroup: 3
    - lines_out:
      - L25
      sources_out:
      - S6
      min_fault_a: 505.8272644362554
      sGroup: 3
    - lines_out:
      - L613
      sources_out:
      - S6
      min_fault_a: 502.7569206525363
      sGroup: 3
    - lines_out:
      - L1314
      sources_out:
      - S6
      min_fault_a: 502.3950929778234
      sGroup: 3
    - lines_out:
      - L1011
      sources_out:
      - S6
      min_fault_a: 502.13536421430234
      sGroup: 3
    - lines_out:
      - L612
      sources_out:
      - S6
      min_fault_a: 501.9050690667345
      sGroup: 3
    - lines_out:
      - L1213
      sources_out:
      - S6
      min_fault_a: 500.90412464787505
      sGroup: 3
    - lines_out: []
      sources_out:
      - S6
      min_fault_a: 500.7879529695783
      sGroup: 3
    - lines_out:
      - L914
      sources_out:
      - S6
      min_fault_a: 498.24771895799245
      sGroup: 3
    - lines_out:
      - L910
      sources_out:
      - S6
      min_fault_a: 497.62029970183295
      sGroup: 3
    - lines_out:
      - L49
      sources_out:
      - S6
      min_fault_a: 497.3799189174547
      sGroup: 3
    - lines_out:
      - L45
      sources_out: []
      min_fault_a: 495.68129685105174
      sGroup: 3
    - lines_out:
      - L79
      sources_out:
      - S6
      min_fault_a: 491.4761321438834
      sGroup: 3
    - lines_out:
      - L611
      sources_out:
      - S8
      min_fault_a: 491.1992106100769
      sGroup: 3
    - lines_out:
      - L23
      sources_out:
      - S2
      min_fault_a: 490.23284996818666
      sGroup: 3
    - lines_out:
      - L78
      sources_out:
      - S3
      min_fault_a: 487.9981634923794
      sGroup: 3
    - lines_out:
      - L1314
      sources_out:
      - S8
      min_fault_a: 487.2982033993181
      sGroup: 3
    - lines_out:
      - L15
      sources_out:
      - S6
      min_fault_a: 485.834255208852
      sGroup: 3
    - lines_out:
      - L1011
      sources_out:
      - S8
      min_fault_a: 485.43503979537786
      sGroup: 3
    - lines_out:
      - L56
      sources_out:
      - S8
      min_fault_a: 483.86676081412224
      sGroup: 3
    - lines_out:
      - L613
      sources_out:
      - S8
      min_fault_a: 481.06294691923813
      sGroup: 3
    - lines_out:
      - L78
      sources_out:
      - S2
      min_fault_a: 480.55296976597026
      sGroup: 3
    - lines_out:
      - L914
      sources_out:
      - S8
      min_fault_a: 480.37090325773767
      sGroup: 3
    - lines_out:
      - L612
      sources_out:
      - S8
      min_fault_a: 478.41991937482237
      sGroup: 3
    - lines_out:
      - L47
      sources_out:
      - S8
      min_fault_a: 477.5359640374954
      sGroup: 3
    - lines_out:
      - L910
      sources_out:
      - S8
      min_fault_a: 477.32425089808413
      sGroup: 3
    - lines_out:
      - L1213
      sources_out:
      - S8
      min_fault_a: 477.3111810172751
      sGroup: 3
    - lines_out: []
      sources_out:
      - S8
      min_fault_a: 476.53840617770356
      sGroup: 3
    - lines_out:
      - L78
      sources_out:
      - S8
      min_fault_a: 476.53839439058754
      sGroup: 3
    - lines_out:
      - L78
      sources_out: []
      min_fault_a: 476.5383943905833
      sGroup: 3
    - lines_out:
      - L49
      sources_out:
      - S8
      min_fault_a: 476.44615111699966
      sGroup: 3
    - lines_out:
      - L23
      sources_out: []
      min_fault_a: 473.6538409907513
      sGroup: 3
    - lines_out:
      - L79
      sources_out:
      - S8
      min_fault_a: 473.01394948856466
      sGroup: 3
    - lines_out:
      - L611
      sources_out:
      - S3
      min_fault_a: 472.9957434824805
      sGroup: 3
    - lines_out:
      - L1314
      sources_out:
      - S3
      min_fault_a: 470.0393762688514
      sGroup: 3
    - lines_out:
      - L47
      sources_out:
      - S3
      min_fault_a: 469.3866938710845
      sGroup: 3
    - lines_out:
      - L25
      sources_out:
      - S8
      min_fault_a: 467.75299555917735
      sGroup: 3
    - lines_out:
      - L1011
      sources_out:
      - S3
      min_fault_a: 467.5854158445171
      sGroup: 3
    - lines_out:
      - L611
      sources_out:
      - S2
      min_fault_a: 465.70648785503585
      sGroup: 3
    - lines_out:
      - L56
      sources_out:
      - S3
      min_fault_a: 463.005621226285
      sGroup: 3
    - lines_out:
      - L613
      sources_out:
      - S3
      min_fault_a: 462.63896847339856
      sGroup: 3
    - lines_out:
      - L914
      sources_out:
      - S3
      min_fault_a: 462.63017460541596
      sGroup: 3
    - lines_out:
      - L1314
      sources_out:
      - S2
      min_fault_a: 462.1427746319075
      sGroup: 4
    - lines_out:
      - L47
      sources_out:
      - S2
      min_fault_a: 461.4404320972418
      sGroup: 4
    - lines_out:
      - L49
      sources_out:
      - S3
      min_fault_a: 461.1232635773845
      sGroup: 4
    - lines_out:
      - L611
      sources_out: []
      min_fault_a: 460.7567835229657
      sGroup: 4
    - lines_out:
      - L1011
      sources_out:
      - S2
      min_fault_a: 460.10652995611304
      sGroup: 4
    - lines_out:
      - L612
      sources_out:
      - S3
      min_fault_a: 459.4315057476156
      sGroup: 4
    - lines_out:
      - L910
      sources_out:
      - S3
      min_fault_a: 459.25596256775435
      sGroup: 4
    - lines_out:
      - L1213
      sources_out:
      - S3
      min_fault_a: 458.6658513635778
      sGroup: 4
    - lines_out: []
      sources_out:
      - S3
      min_fault_a: 457.75138721910804
      sGroup: 4
    - lines_out:
      - L1314
      sources_out: []
      min_fault_a: 456.58076230882415
      sGroup: 4
    - lines_out:
      - L613
      sources_out:
      - S2
      min_fault_a: 456.1352387123167
      sGroup: 4
    - lines_out:
      - L47
      sources_out: []
      min_fault_a: 455.86300843332305
      sGroup: 4
    - lines_out:
      - L914
      sources_out:
      - S2
      min_fault_a: 455.1877367241537
      sGroup: 4
    - lines_out:
      - L1011
      sources_out: []
      min_fault_a: 454.6693632128284
      sGroup: 4
    - lines_out:
      - L56
      sources_out:
      - S2
      min_fault_a: 454.4094625979111
      sGroup: 4
    - lines_out:
      - L49
      sources_out:
      - S2
      min_fault_a: 453.771460750436
      sGroup: 4
    - lines_out:
      - L612
      sources_out:
      - S2
      min_fault_a: 453.218588574539
      sGroup: 4
    - lines_out:
      - L1213
      sources_out:
      - S2
      min_fault_a: 452.15911231713295
      sGroup: 4
    - lines_out:
      - L910
      sources_out:
      - S2
      min_fault_a: 451.92063225642437
      sGroup: 4
    - lines_out:
      - L79
      sources_out:
      - S3
      min_fault_a: 451.88757648466554
      sGroup: 4
    - lines_out:
      - L613
      sources_out: []
      min_fault_a: 451.47872058133584
      sGroup: 4
    - lines_out: []
      sources_out:
      - S2
      min_fault_a: 451.36337917225984
      sGroup: 4
    - lines_out:
      - L914
      sources_out: []
      min_fault_a: 449.615861632079
      sGroup: 4
    - lines_out:
      - L56
      sources_out: []
      min_fault_a: 449.27350938062233
      sGroup: 4
    - lines_out:
      - L612
      sources_out: []
      min_fault_a: 448.86731121855127
      sGroup: 4
    - lines_out:
      - L49
      sources_out: []
      min_fault_a: 448.2189048969323
      sGroup: 4
    - lines_out:
      - L1213
      sources_out: []
      min_fault_a: 447.9550437224692
      sGroup: 4
    - lines_out: []
      sources_out: []
      min_fault_a: 447.2845453392593
      sGroup: 4
    - lines_out:
      - L25
      sources_out:
      - S2
      min_fault_a: 446.9175137552576
      sGroup: 4
    - lines_out:
      - L910
      sources_out: []
      min_fault_a: 446.80764632661834
      sGroup: 4
    - lines_out:
      - L15
      sources_out:
      - S8
      min_fault_a: 446.2165523387091
      sGroup: 4
    - lines_out:
      - L79
      sources_out:
      - S2
      min_fault_a: 445.07717052858703
      sGroup: 4
    - lines_out:
      - L79
      sources_out: []
      min_fault_a: 439.7656972056229
      sGroup: 4
    - lines_out:
      - L25
      sources_out: []
      min_fault_a: 437.11059255020456
      sGroup: 4
    - lines_out:
      - L15
      sources_out:
      - S3
      min_fault_a: 429.0523618137475
      sGroup: 4
    - lines_out:
      - L15
      sources_out:
      - S2
      min_fault_a: 425.82402285758565
      sGroup: 4
    - lines_out:
      - L25
      sources_out:
      - S3
      min_fault_a: 424.03897801558185
      sGroup: 4
    - lines_out:
      - L15
      sources_out: []
      min_fault_a: 408.50622099517864
      sGroup: 4
  R25:
    relay: R25
    width_a: 60.0
    groups:
    - sGroup: 1
      lower_a: 587.5565768554313
      upper_a: 647.5565768554313
      StrVal: 379.3092911820344
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 2
      lower_a: 527.5565768554313
      upper_a: 587.5565768554313
      StrVal: 379.3092911820344
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 3
      lower_a: 467.55657685543133
      upper_a: 527.5565768554313
      StrVal: 379.3092911820344
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 4
      lower_a: 407.55657685543133
      upper_a: 467.55657685543133
      StrVal: 379.3092911820344
      TmMult: 0.025
      curve: standard inverse/IEC
    selection:
    - lines_out:
      - L45
      sources_out: []
      min_fault_a: 647.5565768554313
      sGroup: 1
    - lines_out:
      - L45
      sources_out:
      - S6
      min_fault_a: 637.3517477565484
      sGroup: 1
    - lines_out:
      - L45
      sources_out:
      - S8
      min_fault_a: 616.8652035516343
      sGroup: 1
    - lines_out:
      - L45
      sources_out:
      - S2
      min_fault_a: 594.0464993947619
      sGroup: 1
    - lines_out:
      - L15
      sources_out:
      - S6
      min_fault_a: 588.2207892034876
      sGroup: 1
    - lines_out:
      - L24
      sources_out:
      - S6
      min_fault_a: 560.4345055209752
      sGroup: 2
    - lines_out:
      - L34
      sources_out:
      - S6
      min_fault_a: 549.1678191796279
      sGroup: 2
    - lines_out:
      - L45
      sources_out:
      - S3
      min_fault_a: 541.9790303532728
      sGroup: 2
    - lines_out:
      - L34
      sources_out:
      - S2
      min_fault_a: 534.665806359895
      sGroup: 2
    - lines_out:
      - L15
      sources_out:
      - S2
      min_fault_a: 526.8776074913434
      sGroup: 3
    - lines_out:
      - L34
      sources_out: []
      min_fault_a: 526.2112441479898
      sGroup: 3
    - lines_out:
      - L34
      sources_out:
      - S8
      min_fault_a: 525.7024618354038
      sGroup: 3
    - lines_out:
      - L24
      sources_out:
      - S8
      min_fault_a: 525.3934421889597
      sGroup: 3
    - lines_out:
      - L15
      sources_out:
      - S8
      min_fault_a: 521.6515638139197
      sGroup: 3
    - lines_out:
      - L24
      sources_out: []
      min_fault_a: 515.5590043628614
      sGroup: 3
    - lines_out:
      - L79
      sources_out:
      - S6
      min_fault_a: 513.8385852716639
      sGroup: 3
    - lines_out:
      - L56
      sources_out: []
      min_fault_a: 511.2006507044194
      sGroup: 3
    - lines_out:
      - L56
      sources_out:
      - S2
      min_fault_a: 509.0335072432929
      sGroup: 3
    - lines_out:
      - L24
      sources_out:
      - S2
      min_fault_a: 506.0372889385151
      sGroup: 3
    - lines_out:
      - L914
      sources_out:
      - S6
      min_fault_a: 504.3317912586529
      sGroup: 3
    - lines_out:
      - L15
      sources_out: []
      min_fault_a: 503.9082532750504
      sGroup: 3
    - lines_out:
      - L15
      sources_out:
      - S3
      min_fault_a: 503.4420262873389
      sGroup: 3
    - lines_out:
      - L910
      sources_out:
      - S6
      min_fault_a: 503.2405874049934
      sGroup: 3
    - lines_out:
      - L1314
      sources_out:
      - S6
      min_fault_a: 500.75071253910113
      sGroup: 3
    - lines_out:
      - L56
      sources_out:
      - S8
      min_fault_a: 500.7454077160099
      sGroup: 3
    - lines_out:
      - L1011
      sources_out:
      - S6
      min_fault_a: 498.9127393904891
      sGroup: 3
    - lines_out:
      - L49
      sources_out:
      - S6
      min_fault_a: 493.7990040369438
      sGroup: 3
    - lines_out:
      - L23
      sources_out:
      - S6
      min_fault_a: 493.7837666839232
      sGroup: 3
    - lines_out:
      - L1213
      sources_out:
      - S6
      min_fault_a: 493.34634669226864
      sGroup: 3
    - lines_out: []
      sources_out:
      - S6
      min_fault_a: 492.5673324425652
      sGroup: 3
    - lines_out:
      - L613
      sources_out:
      - S6
      min_fault_a: 492.1690441887913
      sGroup: 3
    - lines_out:
      - L612
      sources_out:
      - S6
      min_fault_a: 491.82975533751056
      sGroup: 3
    - lines_out:
      - L611
      sources_out:
      - S6
      min_fault_a: 491.33923708059183
      sGroup: 3
    - lines_out:
      - L79
      sources_out: []
      min_fault_a: 488.57470213465206
      sGroup: 3
    - lines_out:
      - L78
      sources_out:
      - S6
      min_fault_a: 487.31452732694646
      sGroup: 3
    - lines_out:
      - L47
      sources_out:
      - S6
      min_fault_a: 486.730840921638
      sGroup: 3
    - lines_out:
      - L79
      sources_out:
      - S2
      min_fault_a: 484.34082807194267
      sGroup: 3
    - lines_out:
      - L910
      sources_out: []
      min_fault_a: 482.38372845030085
      sGroup: 3
    - lines_out:
      - L914
      sources_out: []
      min_fault_a: 482.14870476586935
      sGroup: 3
    - lines_out: []
      sources_out: []
      min_fault_a: 479.33598305337557
      sGroup: 3
    - lines_out:
      - L1213
      sources_out: []
      min_fault_a: 479.1744211101542
      sGroup: 3
    - lines_out:
      - L1011
      sources_out: []
      min_fault_a: 478.7245754515727
      sGroup: 3
    - lines_out:
      - L1314
      sources_out: []
      min_fault_a: 478.3343956336244
      sGroup: 3
    - lines_out:
      - L79
      sources_out:
      - S8
      min_fault_a: 477.91937788466447
      sGroup: 3
    - lines_out:
      - L612
      sources_out: []
      min_fault_a: 477.60995887560574
      sGroup: 3
    - lines_out:
      - L613
      sources_out: []
      min_fault_a: 477.22193794761586
      sGroup: 3
    - lines_out:
      - L910
      sources_out:
      - S2
      min_fault_a: 476.79560853162684
      sGroup: 3
    - lines_out:
      - L914
      sources_out:
      - S2
      min_fault_a: 476.46084816370944
      sGroup: 3
    - lines_out:
      - L56
      sources_out:
      - S6
      min_fault_a: 476.33040382088416
      sGroup: 3
    - lines_out:
      - L23
      sources_out: []
      min_fault_a: 475.4038101404728
      sGroup: 3
    - lines_out:
      - L910
      sources_out:
      - S8
      min_fault_a: 475.21356445478864
      sGroup: 3
    - lines_out:
      - L1011
      sources_out:
      - S2
      min_fault_a: 475.01254152625046
      sGroup: 3
    - lines_out: []
      sources_out:
      - S2
      min_fault_a: 474.98272786913964
      sGroup: 3
    - lines_out:
      - L1314
      sources_out:
      - S2
      min_fault_a: 474.965209658315
      sGroup: 3
    - lines_out:
      - L1213
      sources_out:
      - S2
      min_fault_a: 474.8041246740108
      sGroup: 3
    - lines_out:
      - L914
      sources_out:
      - S8
      min_fault_a: 474.491910804902
      sGroup: 3
    - lines_out: []
      sources_out:
      - S8
      min_fault_a: 474.1265024444595
      sGroup: 3
    - lines_out:
      - L78
      sources_out:
      - S8
      min_fault_a: 474.1265006142116
      sGroup: 3
    - lines_out:
      - L78
      sources_out: []
      min_fault_a: 474.12650061421
      sGroup: 3
    - lines_out:
      - L49
      sources_out: []
      min_fault_a: 474.058679835341
      sGroup: 3
    - lines_out:
      - L23
      sources_out:
      - S8
      min_fault_a: 474.0204170965761
      sGroup: 3
    - lines_out:
      - L613
      sources_out:
      - S2
      min_fault_a: 474.01801966552074
      sGroup: 3
    - lines_out:
      - L1213
      sources_out:
      - S8
      min_fault_a: 473.73243370324303
      sGroup: 3
    - lines_out:
      - L612
      sources_out:
      - S2
      min_fault_a: 473.3415187085107
      sGroup: 3
    - lines_out:
      - L23
      sources_out:
      - S2
      min_fault_a: 472.29492199693755
      sGroup: 3
    - lines_out:
      - L612
      sources_out:
      - S8
      min_fault_a: 472.16885271362753
      sGroup: 3
    - lines_out:
      - L611
      sources_out: []
      min_fault_a: 471.99864933359896
      sGroup: 3
    - lines_out:
      - L49
      sources_out:
      - S8
      min_fault_a: 471.88995945815765
      sGroup: 3
    - lines_out:
      - L1011
      sources_out:
      - S8
      min_fault_a: 471.586980882434
      sGroup: 3
    - lines_out:
      - L613
      sources_out:
      - S8
      min_fault_a: 471.3537538307785
      sGroup: 3
    - lines_out:
      - L1314
      sources_out:
      - S8
      min_fault_a: 471.04370045218326
      sGroup: 3
    - lines_out:
      - L49
      sources_out:
      - S2
      min_fault_a: 470.49884250349453
      sGroup: 3
    - lines_out:
      - L611
      sources_out:
      - S2
      min_fault_a: 468.7421061630781
      sGroup: 3
    - lines_out:
      - L24
      sources_out:
      - S3
      min_fault_a: 468.4189557440313
      sGroup: 3
    - lines_out:
      - L78
      sources_out:
      - S2
      min_fault_a: 466.2903806817915
      sGroup: 4
    - lines_out:
      - L56
      sources_out:
      - S3
      min_fault_a: 465.7727610131053
      sGroup: 4
    - lines_out:
      - L611
      sources_out:
      - S8
      min_fault_a: 465.4203879247352
      sGroup: 4
    - lines_out:
      - L47
      sources_out:
      - S8
      min_fault_a: 461.7001079647674
      sGroup: 4
    - lines_out:
      - L23
      sources_out:
      - S3
      min_fault_a: 459.56444938078386
      sGroup: 4
    - lines_out:
      - L47
      sources_out: []
      min_fault_a: 458.1996053084813
      sGroup: 4
    - lines_out:
      - L47
      sources_out:
      - S2
      min_fault_a: 449.0398691780755
      sGroup: 4
    - lines_out:
      - L79
      sources_out:
      - S3
      min_fault_a: 442.5856495521648
      sGroup: 4
    - lines_out:
      - L914
      sources_out:
      - S3
      min_fault_a: 434.73676269253457
      sGroup: 4
    - lines_out:
      - L910
      sources_out:
      - S3
      min_fault_a: 434.3254076469233
      sGroup: 4
    - lines_out: []
      sources_out:
      - S3
      min_fault_a: 434.22402569901726
      sGroup: 4
    - lines_out:
      - L1213
      sources_out:
      - S3
      min_fault_a: 434.0235857509647
      sGroup: 4
    - lines_out:
      - L34
      sources_out:
      - S3
      min_fault_a: 433.4763945728184
      sGroup: 4
    - lines_out:
      - L1011
      sources_out:
      - S3
      min_fault_a: 432.99051319492315
      sGroup: 4
    - lines_out:
      - L613
      sources_out:
      - S3
      min_fault_a: 432.8462059768399
      sGroup: 4
    - lines_out:
      - L1314
      sources_out:
      - S3
      min_fault_a: 432.4997492726493
      sGroup: 4
    - lines_out:
      - L612
      sources_out:
      - S3
      min_fault_a: 432.3908325334709
      sGroup: 4
    - lines_out:
      - L49
      sources_out:
      - S3
      min_fault_a: 428.6076316024645
      sGroup: 4
    - lines_out:
      - L611
      sources_out:
      - S3
      min_fault_a: 428.1532833112987
      sGroup: 4
    - lines_out:
      - L78
      sources_out:
      - S3
      min_fault_a: 426.05504129936133
      sGroup: 4
    - lines_out:
      - L47
      sources_out:
      - S3
      min_fault_a: 420.8299220043113
      sGroup: 4
  R32:
    relay: R32
    width_a: 40.0
    groups:
    - sGroup: 1
      lower_a: 401.4958527134547
      upper_a: 441.4958527134547
      StrVal: 324.66787752148826
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 2
      lower_a: 321.4958527134547
      upper_a: 361.4958527134547
      StrVal: 321.4958527134547
      TmMult: 0.025
      curve: standard inverse/IEC
    selection:
    - lines_out:
      - L34
      sources_out:
      - S1
      min_fault_a: 441.4958527134547
      sGroup: 1
    - lines_out:
      - L34
      sources_out:
      - S6
      min_fault_a: 439.06714764179577
      sGroup: 1
    - lines_out:
      - L34
      sources_out:
      - S2
      min_fault_a: 439.04566960626084
      sGroup: 1
    - lines_out:
      - L34
      sources_out:
      - S8
      min_fault_a: 438.94712369509455
      sGroup: 1
    - lines_out:
      - L34
      sources_out: []
      min_fault_a: 438.8900751962954
      sGroup: 1
    - lines_out:
      - L24
      sources_out:
      - S2
      min_fault_a: 349.7750668707893
      sGroup: 2
    - lines_out:
      - L12
      sources_out:
      - S2
      min_fault_a: 338.717509210846
      sGroup: 2
    - lines_out:
      - L79
      sources_out:
      - S2
      min_fault_a: 335.9748375246295
      sGroup: 2
    - lines_out:
      - L25
      sources_out:
      - S2
      min_fault_a: 333.42810292060625
      sGroup: 2
    - lines_out:
      - L910
      sources_out:
      - S2
      min_fault_a: 332.73197884764664
      sGroup: 2
    - lines_out:
      - L914
      sources_out:
      - S2
      min_fault_a: 331.84119178220294
      sGroup: 2
    - lines_out:
      - L56
      sources_out:
      - S2
      min_fault_a: 331.43286694248553
      sGroup: 2
    - lines_out: []
      sources_out:
      - S2
      min_fault_a: 330.74505183327716
      sGroup: 2
    - lines_out:
      - L1213
      sources_out:
      - S2
      min_fault_a: 330.5577366258313
      sGroup: 2
    - lines_out:
      - L24
      sources_out: []
      min_fault_a: 330.38717510741907
      sGroup: 2
    - lines_out:
      - L45
      sources_out:
      - S2
      min_fault_a: 330.2145418106098
      sGroup: 2
    - lines_out:
      - L49
      sources_out:
      - S2
      min_fault_a: 330.1685832242681
      sGroup: 2
    - lines_out:
      - L612
      sources_out:
      - S2
      min_fault_a: 329.84915957026874
      sGroup: 2
    - lines_out:
      - L613
      sources_out:
      - S2
      min_fault_a: 328.8860416309729
      sGroup: 2
    - lines_out:
      - L1011
      sources_out:
      - S2
      min_fault_a: 328.4952584093153
      sGroup: 2
    - lines_out:
      - L1314
      sources_out:
      - S2
      min_fault_a: 328.0178527839141
      sGroup: 2
    - lines_out:
      - L79
      sources_out:
      - S1
      min_fault_a: 327.22388039985066
      sGroup: 2
    - lines_out:
      - L45
      sources_out: []
      min_fault_a: 326.3582982278483
      sGroup: 2
    - lines_out:
      - L24
      sources_out:
      - S1
      min_fault_a: 326.1032422632048
      sGroup: 2
    - lines_out:
      - L79
      sources_out: []
      min_fault_a: 325.849305134197
      sGroup: 2
    - lines_out:
      - L45
      sources_out:
      - S1
      min_fault_a: 325.4184334392968
      sGroup: 2
  R34:
    relay: R34
    width_a: 45.0
    groups:
    - sGroup: 1
      lower_a: 425.6813148143024
      upper_a: 470.6813148143024
      StrVal: 372.8119345650132
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 2
      lower_a: 380.6813148143024
      upper_a: 425.6813148143024
      StrVal: 372.8119345650132
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 3
      lower_a: 335.6813148143024
      upper_a: 380.6813148143024
      StrVal: 335.6813148143024
      TmMult: 0.025
      curve: standard inverse/IEC
    selection:
    - lines_out:
      - L24
      sources_out:
      - S6
      min_fault_a: 470.6813148143024
      sGroup: 1
    - lines_out:
      - L24
      sources_out:
      - S8
      min_fault_a: 445.43556800709786
      sGroup: 1
    - lines_out:
      - L23
      sources_out:
      - S1
      min_fault_a: 441.437568710212
      sGroup: 1
    - lines_out:
      - L23
      sources_out:
      - S8
      min_fault_a: 439.02706700864303
      sGroup: 1
    - lines_out:
      - L23
      sources_out:
      - S2
      min_fault_a: 439.0166814803838
      sGroup: 1
    - lines_out:
      - L23
      sources_out: []
      min_fault_a: 438.87958921427116
      sGroup: 1
    - lines_out:
      - L23
      sources_out:
      - S6
      min_fault_a: 436.4691336345994
      sGroup: 1
    - lines_out:
      - L24
      sources_out:
      - S1
      min_fault_a: 427.6724158594742
      sGroup: 1
    - lines_out:
      - L25
      sources_out:
      - S6
      min_fault_a: 427.2574730100273
      sGroup: 1
    - lines_out:
      - L56
      sources_out:
      - S6
      min_fault_a: 423.30908344276725
      sGroup: 2
    - lines_out:
      - L15
      sources_out:
      - S6
      min_fault_a: 420.8953132482528
      sGroup: 2
    - lines_out:
      - L78
      sources_out:
      - S6
      min_fault_a: 420.8314676152094
      sGroup: 2
    - lines_out:
      - L24
      sources_out: []
      min_fault_a: 416.91508167181786
      sGroup: 2
    - lines_out:
      - L45
      sources_out:
      - S6
      min_fault_a: 412.31843651387635
      sGroup: 2
    - lines_out:
      - L25
      sources_out:
      - S8
      min_fault_a: 406.7429720863642
      sGroup: 2
    - lines_out:
      - L611
      sources_out:
      - S6
      min_fault_a: 406.5705758321331
      sGroup: 2
    - lines_out:
      - L613
      sources_out:
      - S6
      min_fault_a: 405.0518419280303
      sGroup: 2
    - lines_out:
      - L612
      sources_out:
      - S6
      min_fault_a: 404.8278014469305
      sGroup: 2
    - lines_out: []
      sources_out:
      - S6
      min_fault_a: 404.3075318734527
      sGroup: 2
    - lines_out:
      - L1213
      sources_out:
      - S6
      min_fault_a: 404.1947097895574
      sGroup: 2
    - lines_out:
      - L1011
      sources_out:
      - S6
      min_fault_a: 402.95240158942187
      sGroup: 2
    - lines_out:
      - L1314
      sources_out:
      - S6
      min_fault_a: 402.6641225588241
      sGroup: 2
    - lines_out:
      - L47
      sources_out:
      - S6
      min_fault_a: 401.14538343725064
      sGroup: 2
    - lines_out:
      - L49
      sources_out:
      - S6
      min_fault_a: 400.25056521840224
      sGroup: 2
    - lines_out:
      - L611
      sources_out:
      - S8
      min_fault_a: 399.4970200166983
      sGroup: 2
    - lines_out:
      - L914
      sources_out:
      - S6
      min_fault_a: 399.08342250964614
      sGroup: 2
    - lines_out:
      - L910
      sources_out:
      - S6
      min_fault_a: 398.99187278587897
      sGroup: 2
    - lines_out:
      - L45
      sources_out:
      - S8
      min_fault_a: 398.9504161301777
      sGroup: 2
    - lines_out:
      - L1314
      sources_out:
      - S8
      min_fault_a: 396.3362336798705
      sGroup: 2
    - lines_out:
      - L15
      sources_out:
      - S8
      min_fault_a: 396.251602271426
      sGroup: 2
    - lines_out:
      - L79
      sources_out:
      - S6
      min_fault_a: 395.8203004919327
      sGroup: 2
    - lines_out:
      - L1011
      sources_out:
      - S8
      min_fault_a: 395.79325740397536
      sGroup: 2
    - lines_out:
      - L613
      sources_out:
      - S8
      min_fault_a: 395.10751318574927
      sGroup: 2
    - lines_out:
      - L25
      sources_out:
      - S1
      min_fault_a: 394.4270595204548
      sGroup: 2
    - lines_out:
      - L612
      sources_out:
      - S8
      min_fault_a: 394.11699198635324
      sGroup: 2
    - lines_out:
      - L1213
      sources_out:
      - S8
      min_fault_a: 393.4477366244412
      sGroup: 2
    - lines_out: []
      sources_out:
      - S8
      min_fault_a: 393.23457200404374
      sGroup: 2
    - lines_out:
      - L78
      sources_out:
      - S8
      min_fault_a: 393.23456571308145
      sGroup: 2
    - lines_out:
      - L78
      sources_out: []
      min_fault_a: 393.2345657130794
      sGroup: 2
    - lines_out:
      - L914
      sources_out:
      - S8
      min_fault_a: 392.6924625358841
      sGroup: 2
    - lines_out:
      - L910
      sources_out:
      - S8
      min_fault_a: 391.7622749540112
      sGroup: 2
    - lines_out:
      - L56
      sources_out:
      - S8
      min_fault_a: 391.2924006779842
      sGroup: 2
    - lines_out:
      - L49
      sources_out:
      - S8
      min_fault_a: 391.06217653863143
      sGroup: 2
    - lines_out:
      - L12
      sources_out:
      - S6
      min_fault_a: 390.6793165085198
      sGroup: 2
    - lines_out:
      - L25
      sources_out: []
      min_fault_a: 390.46580714994116
      sGroup: 2
    - lines_out:
      - L47
      sources_out:
      - S8
      min_fault_a: 390.0812167080595
      sGroup: 2
    - lines_out:
      - L79
      sources_out:
      - S8
      min_fault_a: 390.031501013745
      sGroup: 2
    - lines_out:
      - L12
      sources_out:
      - S8
      min_fault_a: 388.9543277903918
      sGroup: 2
    - lines_out:
      - L611
      sources_out:
      - S1
      min_fault_a: 387.1659419640606
      sGroup: 2
    - lines_out:
      - L45
      sources_out:
      - S1
      min_fault_a: 386.8831858208845
      sGroup: 2
    - lines_out:
      - L15
      sources_out:
      - S1
      min_fault_a: 386.1794366110823
      sGroup: 2
    - lines_out:
      - L12
      sources_out:
      - S1
      min_fault_a: 386.1756022508251
      sGroup: 2
    - lines_out:
      - L12
      sources_out: []
      min_fault_a: 384.12782250438505
      sGroup: 2
    - lines_out:
      - L1314
      sources_out:
      - S1
      min_fault_a: 383.4588536464956
      sGroup: 2
    - lines_out:
      - L613
      sources_out:
      - S1
      min_fault_a: 383.08733835734034
      sGroup: 2
    - lines_out:
      - L1011
      sources_out:
      - S1
      min_fault_a: 383.0816268859306
      sGroup: 2
    - lines_out:
      - L611
      sources_out: []
      min_fault_a: 383.06998737122245
      sGroup: 2
    - lines_out:
      - L612
      sources_out:
      - S1
      min_fault_a: 382.24682687378015
      sGroup: 2
    - lines_out:
      - L24
      sources_out:
      - S2
      min_fault_a: 381.76106924598946
      sGroup: 2
    - lines_out:
      - L1213
      sources_out:
      - S1
      min_fault_a: 381.45220660994465
      sGroup: 2
    - lines_out:
      - L47
      sources_out:
      - S1
      min_fault_a: 381.35710678192925
      sGroup: 2
    - lines_out: []
      sources_out:
      - S1
      min_fault_a: 381.30414539660757
      sGroup: 2
    - lines_out:
      - L914
      sources_out:
      - S1
      min_fault_a: 379.8350141986747
      sGroup: 3
    - lines_out:
      - L56
      sources_out:
      - S1
      min_fault_a: 379.80753225357563
      sGroup: 3
    - lines_out:
      - L1314
      sources_out: []
      min_fault_a: 379.7230229303169
      sGroup: 3
    - lines_out:
      - L49
      sources_out:
      - S1
      min_fault_a: 379.63644610480634
      sGroup: 3
    - lines_out:
      - L1011
      sources_out: []
      min_fault_a: 379.33213546553384
      sGroup: 3
    - lines_out:
      - L613
      sources_out: []
      min_fault_a: 379.1744391433114
      sGroup: 3
    - lines_out:
      - L910
      sources_out:
      - S1
      min_fault_a: 379.12555097719934
      sGroup: 3
    - lines_out:
      - L612
      sources_out: []
      min_fault_a: 378.31832115271817
      sGroup: 3
    - lines_out:
      - L15
      sources_out: []
      min_fault_a: 378.07833278768794
      sGroup: 3
    - lines_out:
      - L47
      sources_out: []
      min_fault_a: 377.8082153939314
      sGroup: 3
    - lines_out:
      - L1213
      sources_out: []
      min_fault_a: 377.64300690230664
      sGroup: 3
    - lines_out: []
      sources_out: []
      min_fault_a: 377.4894564810932
      sGroup: 3
    - lines_out:
      - L45
      sources_out: []
      min_fault_a: 377.4143491010109
      sGroup: 3
    - lines_out:
      - L79
      sources_out:
      - S1
      min_fault_a: 376.37149270324244
      sGroup: 3
    - lines_out:
      - L914
      sources_out: []
      min_fault_a: 376.0460221834842
      sGroup: 3
    - lines_out:
      - L49
      sources_out: []
      min_fault_a: 375.76600733774956
      sGroup: 3
    - lines_out:
      - L910
      sources_out: []
      min_fault_a: 375.2643899706637
      sGroup: 3
    - lines_out:
      - L56
      sources_out: []
      min_fault_a: 375.2451963913825
      sGroup: 3
    - lines_out:
      - L78
      sources_out:
      - S1
      min_fault_a: 375.10454974420446
      sGroup: 3
  R42:
    relay: R42
    width_a: 55.0
    groups:
    - sGroup: 1
      lower_a: 529.8510801512965
      upper_a: 584.8510801512965
      StrVal: 385.03396558088906
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 2
      lower_a: 419.8510801512965
      upper_a: 474.8510801512965
      StrVal: 385.03396558088906
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 3
      lower_a: 364.8510801512965
      upper_a: 419.8510801512965
      StrVal: 364.8510801512965
      TmMult: 0.025
      curve: standard inverse/IEC
    selection:
    - lines_out:
      - L23
      sources_out:
      - S2
      min_fault_a: 584.8510801512965
      sGroup: 1
    - lines_out:
      - L23
      sources_out: []
      min_fault_a: 563.1739072678793
      sGroup: 1
    - lines_out:
      - L23
      sources_out:
      - S8
      min_fault_a: 472.24792723518306
      sGroup: 2
    - lines_out:
      - L23
      sources_out:
      - S1
      min_fault_a: 450.4861750365929
      sGroup: 2
    - lines_out:
      - L25
      sources_out:
      - S2
      min_fault_a: 443.17621722408705
      sGroup: 2
    - lines_out:
      - L25
      sources_out:
      - S3
      min_fault_a: 438.5819743756958
      sGroup: 2
    - lines_out:
      - L25
      sources_out: []
      min_fault_a: 411.92343487430134
      sGroup: 3
    - lines_out:
      - L23
      sources_out:
      - S6
      min_fault_a: 393.2325381867322
      sGroup: 3
    - lines_out:
      - L25
      sources_out:
      - S8
      min_fault_a: 389.03127087641894
      sGroup: 3
    - lines_out:
      - L34
      sources_out:
      - S3
      min_fault_a: 386.6356420106846
      sGroup: 3
  R43:
    relay: R43
    width_a: 75.0
    groups:
    - sGroup: 1
      lower_a: 718.5491730043263
      upper_a: 793.5491730043263
      StrVal: 372.8119345650132
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 2
      lower_a: 568.5491730043263
      upper_a: 643.5491730043263
      StrVal: 372.8119345650132
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 3
      lower_a: 493.54917300432635
      upper_a: 568.5491730043263
      StrVal: 372.8119345650132
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 4
      lower_a: 418.54917300432635
      upper_a: 493.54917300432635
      StrVal: 372.8119345650132
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 5
      lower_a: 343.54917300432635
      upper_a: 418.54917300432635
      StrVal: 343.54917300432635
      TmMult: 0.025
      curve: standard inverse/IEC
    selection:
    - lines_out:
      - L23
      sources_out:
      - S3
      min_fault_a: 793.5491730043263
      sGroup: 1
    - lines_out:
      - L23
      sources_out: []
      min_fault_a: 578.0654333312442
      sGroup: 2
    - lines_out:
      - L24
      sources_out:
      - S3
      min_fault_a: 567.4600711795175
      sGroup: 3
    - lines_out:
      - L23
      sources_out:
      - S2
      min_fault_a: 558.8514871574857
      sGroup: 3
    - lines_out:
      - L23
      sources_out:
      - S1
      min_fault_a: 547.5450835179133
      sGroup: 3
    - lines_out:
      - L47
      sources_out:
      - S3
      min_fault_a: 544.6655400685775
      sGroup: 3
    - lines_out:
      - L23
      sources_out:
      - S8
      min_fault_a: 543.239613455636
      sGroup: 3
    - lines_out:
      - L23
      sources_out:
      - S6
      min_fault_a: 533.2925826645984
      sGroup: 3
    - lines_out:
      - L25
      sources_out:
      - S3
      min_fault_a: 531.0582852474172
      sGroup: 3
    - lines_out:
      - L25
      sources_out:
      - S2
      min_fault_a: 525.4623246650904
      sGroup: 3
    - lines_out:
      - L56
      sources_out:
      - S2
      min_fault_a: 523.2237797578985
      sGroup: 3
    - lines_out: []
      sources_out:
      - S2
      min_fault_a: 520.6495021135122
      sGroup: 3
    - lines_out:
      - L1213
      sources_out:
      - S2
      min_fault_a: 519.8790817450954
      sGroup: 3
    - lines_out:
      - L612
      sources_out:
      - S2
      min_fault_a: 519.6332662826084
      sGroup: 3
    - lines_out:
      - L613
      sources_out:
      - S2
      min_fault_a: 518.3925081073534
      sGroup: 3
    - lines_out:
      - L24
      sources_out:
      - S2
      min_fault_a: 515.5193418998855
      sGroup: 3
    - lines_out:
      - L611
      sources_out:
      - S2
      min_fault_a: 512.4865514811019
      sGroup: 3
    - lines_out:
      - L78
      sources_out:
      - S3
      min_fault_a: 511.9854945736874
      sGroup: 3
    - lines_out:
      - L1011
      sources_out:
      - S2
      min_fault_a: 511.2660840365358
      sGroup: 3
    - lines_out:
      - L1314
      sources_out:
      - S2
      min_fault_a: 509.3009549538124
      sGroup: 3
    - lines_out:
      - L56
      sources_out:
      - S3
      min_fault_a: 507.91350854228557
      sGroup: 3
    - lines_out: []
      sources_out:
      - S3
      min_fault_a: 507.59792695139026
      sGroup: 3
    - lines_out:
      - L910
      sources_out:
      - S2
      min_fault_a: 507.29604830829805
      sGroup: 3
    - lines_out:
      - L914
      sources_out:
      - S2
      min_fault_a: 505.9263035269447
      sGroup: 3
    - lines_out:
      - L1213
      sources_out:
      - S3
      min_fault_a: 505.7251579579345
      sGroup: 3
    - lines_out:
      - L612
      sources_out:
      - S3
      min_fault_a: 505.32694257950413
      sGroup: 3
    - lines_out:
      - L613
      sources_out:
      - S3
      min_fault_a: 504.1483077852418
      sGroup: 3
    - lines_out:
      - L49
      sources_out:
      - S2
      min_fault_a: 500.22849887852345
      sGroup: 3
    - lines_out:
      - L611
      sources_out:
      - S3
      min_fault_a: 498.5725906258715
      sGroup: 3
    - lines_out:
      - L79
      sources_out:
      - S3
      min_fault_a: 498.17148790871533
      sGroup: 3
    - lines_out:
      - L49
      sources_out:
      - S3
      min_fault_a: 495.4273544139552
      sGroup: 3
    - lines_out:
      - L25
      sources_out: []
      min_fault_a: 494.4140129609299
      sGroup: 3
    - lines_out:
      - L1011
      sources_out:
      - S3
      min_fault_a: 492.85302506113646
      sGroup: 4
    - lines_out:
      - L1314
      sources_out:
      - S3
      min_fault_a: 489.32983578451154
      sGroup: 4
    - lines_out:
      - L24
      sources_out: []
      min_fault_a: 484.21822264301903
      sGroup: 4
    - lines_out:
      - L910
      sources_out:
      - S3
      min_fault_a: 478.1319474132457
      sGroup: 4
    - lines_out:
      - L914
      sources_out:
      - S3
      min_fault_a: 477.7687751360648
      sGroup: 4
    - lines_out:
      - L45
      sources_out:
      - S2
      min_fault_a: 469.90490096692736
      sGroup: 4
    - lines_out:
      - L47
      sources_out:
      - S2
      min_fault_a: 469.4025460492298
      sGroup: 4
    - lines_out:
      - L78
      sources_out:
      - S2
      min_fault_a: 454.5711343602293
      sGroup: 4
    - lines_out:
      - L47
      sources_out: []
      min_fault_a: 447.7386000664704
      sGroup: 4
    - lines_out:
      - L15
      sources_out:
      - S2
      min_fault_a: 444.24208482081315
      sGroup: 4
    - lines_out:
      - L12
      sources_out:
      - S3
      min_fault_a: 441.1669108291691
      sGroup: 4
    - lines_out:
      - L12
      sources_out:
      - S2
      min_fault_a: 440.21649748816407
      sGroup: 4
    - lines_out:
      - L45
      sources_out:
      - S3
      min_fault_a: 438.10885021081134
      sGroup: 4
    - lines_out:
      - L15
      sources_out:
      - S3
      min_fault_a: 434.304272415454
      sGroup: 4
    - lines_out:
      - L56
      sources_out:
      - S8
      min_fault_a: 426.4871749327072
      sGroup: 4
    - lines_out:
      - L79
      sources_out:
      - S2
      min_fault_a: 423.26640178447053
      sGroup: 4
    - lines_out:
      - L25
      sources_out:
      - S8
      min_fault_a: 421.34996891181544
      sGroup: 4
    - lines_out:
      - L47
      sources_out:
      - S8
      min_fault_a: 417.17588281999707
      sGroup: 5
    - lines_out: []
      sources_out:
      - S8
      min_fault_a: 415.23093259542367
      sGroup: 5
    - lines_out:
      - L78
      sources_out:
      - S8
      min_fault_a: 415.23092199613063
      sGroup: 5
    - lines_out:
      - L78
      sources_out: []
      min_fault_a: 415.2309219961282
      sGroup: 5
    - lines_out:
      - L613
      sources_out:
      - S8
      min_fault_a: 414.86271707296584
      sGroup: 5
    - lines_out:
      - L1213
      sources_out:
      - S8
      min_fault_a: 414.5506828767976
      sGroup: 5
    - lines_out:
      - L612
      sources_out:
      - S8
      min_fault_a: 413.9243450675094
      sGroup: 5
    - lines_out:
      - L56
      sources_out: []
      min_fault_a: 413.5045254594552
      sGroup: 5
    - lines_out: []
      sources_out: []
      min_fault_a: 411.0530685989455
      sGroup: 5
    - lines_out:
      - L1213
      sources_out: []
      min_fault_a: 410.58911574502827
      sGroup: 5
    - lines_out:
      - L611
      sources_out:
      - S8
      min_fault_a: 409.8177300663622
      sGroup: 5
    - lines_out:
      - L613
      sources_out: []
      min_fault_a: 409.05478297212767
      sGroup: 5
    - lines_out:
      - L612
      sources_out: []
      min_fault_a: 408.90598609973875
      sGroup: 5
    - lines_out:
      - L49
      sources_out:
      - S8
      min_fault_a: 407.1093444671753
      sGroup: 5
    - lines_out:
      - L1011
      sources_out:
      - S8
      min_fault_a: 403.7704865971346
      sGroup: 5
    - lines_out:
      - L611
      sources_out: []
      min_fault_a: 403.57491080388894
      sGroup: 5
    - lines_out:
      - L79
      sources_out: []
      min_fault_a: 401.7002948790585
      sGroup: 5
    - lines_out:
      - L1314
      sources_out:
      - S8
      min_fault_a: 400.7737921792061
      sGroup: 5
    - lines_out:
      - L49
      sources_out: []
      min_fault_a: 400.59064414668194
      sGroup: 5
    - lines_out:
      - L1011
      sources_out: []
      min_fault_a: 396.3066826728021
      sGroup: 5
    - lines_out:
      - L24
      sources_out:
      - S8
      min_fault_a: 395.0843619125967
      sGroup: 5
    - lines_out:
      - L1314
      sources_out: []
      min_fault_a: 392.67663085136286
      sGroup: 5
    - lines_out:
      - L910
      sources_out:
      - S8
      min_fault_a: 389.6031736752115
      sGroup: 5
    - lines_out:
      - L914
      sources_out:
      - S8
      min_fault_a: 389.48116276852903
      sGroup: 5
    - lines_out:
      - L47
      sources_out:
      - S6
      min_fault_a: 386.16689448083594
      sGroup: 5
    - lines_out:
      - L910
      sources_out: []
      min_fault_a: 381.55169154673075
      sGroup: 5
    - lines_out:
      - L914
      sources_out: []
      min_fault_a: 381.02316282870214
      sGroup: 5
  R45:
    relay: R45
    width_a: 55.0
    groups:
    - sGroup: 1
      lower_a: 508.9840638352973
      upper_a: 563.9840638352973
      StrVal: 254.49203191764866
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 2
      lower_a: 453.9840638352973
      upper_a: 508.9840638352973
      StrVal: 226.99203191764866
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 3
      lower_a: 398.9840638352973
      upper_a: 453.9840638352973
      StrVal: 205.58405576365305
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 4
      lower_a: 343.9840638352973
      upper_a: 398.9840638352973
      StrVal: 205.58405576365305
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 5
      lower_a: 288.9840638352973
      upper_a: 343.9840638352973
      StrVal: 205.58405576365305
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 6
      lower_a: 233.98406383529732
      upper_a: 288.9840638352973
      StrVal: 205.58405576365305
      TmMult: 0.025
      curve: standard inverse/IEC
    selection:
    - lines_out:
      - L25
      sources_out: []
      min_fault_a: 563.9840638352973
      sGroup: 1
    - lines_out:
      - L25
      sources_out:
      - S8
      min_fault_a: 509.62240835348143
      sGroup: 1
    - lines_out:
      - L25
      sources_out:
      - S2
      min_fault_a: 499.5498050143971
      sGroup: 2
    - lines_out:
      - L56
      sources_out:
      - S2
      min_fault_a: 496.0675802112689
      sGroup: 2
    - lines_out:
      - L25
      sources_out:
      - S6
      min_fault_a: 493.976436635022
      sGroup: 2
    - lines_out:
      - L56
      sources_out: []
      min_fault_a: 481.8633474035541
      sGroup: 2
    - lines_out:
      - L25
      sources_out:
      - S1
      min_fault_a: 469.63736529802156
      sGroup: 2
    - lines_out:
      - L25
      sources_out:
      - S3
      min_fault_a: 452.63276028048983
      sGroup: 3
    - lines_out:
      - L56
      sources_out:
      - S8
      min_fault_a: 448.83634727795817
      sGroup: 3
    - lines_out:
      - L23
      sources_out: []
      min_fault_a: 433.8334217214584
      sGroup: 3
    - lines_out:
      - L23
      sources_out:
      - S2
      min_fault_a: 431.1631878567607
      sGroup: 3
    - lines_out:
      - L79
      sources_out: []
      min_fault_a: 419.485874545108
      sGroup: 3
    - lines_out:
      - L15
      sources_out:
      - S2
      min_fault_a: 412.13618272588104
      sGroup: 3
    - lines_out:
      - L79
      sources_out:
      - S2
      min_fault_a: 408.5651509178906
      sGroup: 3
    - lines_out:
      - L15
      sources_out: []
      min_fault_a: 407.4048270262126
      sGroup: 3
    - lines_out:
      - L24
      sources_out: []
      min_fault_a: 407.0211856655101
      sGroup: 3
    - lines_out:
      - L914
      sources_out: []
      min_fault_a: 404.57877192691393
      sGroup: 3
    - lines_out:
      - L910
      sources_out: []
      min_fault_a: 404.3507296740442
      sGroup: 3
    - lines_out:
      - L1011
      sources_out: []
      min_fault_a: 400.196604797597
      sGroup: 3
    - lines_out:
      - L1314
      sources_out: []
      min_fault_a: 399.8202221614167
      sGroup: 3
    - lines_out: []
      sources_out: []
      min_fault_a: 399.22633579907716
      sGroup: 3
    - lines_out:
      - L1213
      sources_out: []
      min_fault_a: 398.9921404118021
      sGroup: 3
    - lines_out:
      - L613
      sources_out: []
      min_fault_a: 395.968116267861
      sGroup: 4
    - lines_out:
      - L612
      sources_out: []
      min_fault_a: 395.73335045893265
      sGroup: 4
    - lines_out:
      - L56
      sources_out:
      - S1
      min_fault_a: 395.393706766887
      sGroup: 4
    - lines_out:
      - L12
      sources_out: []
      min_fault_a: 393.9098120596124
      sGroup: 4
    - lines_out:
      - L15
      sources_out:
      - S1
      min_fault_a: 393.8843763420254
      sGroup: 4
    - lines_out:
      - L12
      sources_out:
      - S1
      min_fault_a: 393.8686982647374
      sGroup: 4
    - lines_out:
      - L23
      sources_out:
      - S1
      min_fault_a: 393.51291674583297
      sGroup: 4
    - lines_out:
      - L914
      sources_out:
      - S2
      min_fault_a: 393.2858501318942
      sGroup: 4
    - lines_out:
      - L910
      sources_out:
      - S2
      min_fault_a: 392.7870409008603
      sGroup: 4
    - lines_out:
      - L1314
      sources_out:
      - S2
      min_fault_a: 392.1125299275839
      sGroup: 4
    - lines_out:
      - L1011
      sources_out:
      - S2
      min_fault_a: 391.2004829452285
      sGroup: 4
    - lines_out:
      - L49
      sources_out: []
      min_fault_a: 391.1204399410811
      sGroup: 4
    - lines_out: []
      sources_out:
      - S2
      min_fault_a: 390.92923240322244
      sGroup: 4
    - lines_out:
      - L1213
      sources_out:
      - S2
      min_fault_a: 390.6282740554381
      sGroup: 4
    - lines_out:
      - L24
      sources_out:
      - S1
      min_fault_a: 389.88020391251763
      sGroup: 4
    - lines_out:
      - L613
      sources_out:
      - S2
      min_fault_a: 388.6427142477912
      sGroup: 4
    - lines_out:
      - L24
      sources_out:
      - S2
      min_fault_a: 388.5307422575828
      sGroup: 4
    - lines_out:
      - L611
      sources_out: []
      min_fault_a: 387.74511926550525
      sGroup: 4
    - lines_out:
      - L612
      sources_out:
      - S2
      min_fault_a: 387.28763949393203
      sGroup: 4
    - lines_out:
      - L56
      sources_out:
      - S3
      min_fault_a: 386.0692538074436
      sGroup: 4
    - lines_out:
      - L79
      sources_out:
      - S6
      min_fault_a: 383.2070839937368
      sGroup: 4
    - lines_out:
      - L49
      sources_out:
      - S2
      min_fault_a: 382.64559734270665
      sGroup: 4
    - lines_out:
      - L23
      sources_out:
      - S8
      min_fault_a: 382.4210339880127
      sGroup: 4
    - lines_out:
      - L611
      sources_out:
      - S2
      min_fault_a: 378.62966752699356
      sGroup: 4
    - lines_out:
      - L79
      sources_out:
      - S1
      min_fault_a: 377.82586790340855
      sGroup: 4
    - lines_out:
      - L15
      sources_out:
      - S6
      min_fault_a: 373.4879464861536
      sGroup: 4
    - lines_out:
      - L15
      sources_out:
      - S8
      min_fault_a: 368.22229454785946
      sGroup: 4
    - lines_out:
      - L910
      sources_out:
      - S1
      min_fault_a: 361.617827248383
      sGroup: 4
    - lines_out:
      - L47
      sources_out: []
      min_fault_a: 360.8636138932374
      sGroup: 4
    - lines_out:
      - L914
      sources_out:
      - S1
      min_fault_a: 360.8470322151616
      sGroup: 4
    - lines_out:
      - L914
      sources_out:
      - S6
      min_fault_a: 360.6484485419045
      sGroup: 4
    - lines_out:
      - L23
      sources_out:
      - S6
      min_fault_a: 358.9227648594289
      sGroup: 4
    - lines_out:
      - L1213
      sources_out:
      - S1
      min_fault_a: 357.16913427332713
      sGroup: 4
    - lines_out:
      - L79
      sources_out:
      - S8
      min_fault_a: 356.5205883784895
      sGroup: 4
    - lines_out: []
      sources_out:
      - S1
      min_fault_a: 356.51001545696244
      sGroup: 4
    - lines_out:
      - L910
      sources_out:
      - S6
      min_fault_a: 356.5052229187502
      sGroup: 4
    - lines_out:
      - L1314
      sources_out:
      - S6
      min_fault_a: 354.6443382668847
      sGroup: 4
    - lines_out:
      - L612
      sources_out:
      - S1
      min_fault_a: 354.2726284146351
      sGroup: 4
    - lines_out:
      - L1011
      sources_out:
      - S1
      min_fault_a: 353.8011363120097
      sGroup: 4
    - lines_out:
      - L1314
      sources_out:
      - S1
      min_fault_a: 352.76085368464896
      sGroup: 4
    - lines_out:
      - L613
      sources_out:
      - S1
      min_fault_a: 352.42220401130567
      sGroup: 4
    - lines_out:
      - L1011
      sources_out:
      - S6
      min_fault_a: 351.1801571832271
      sGroup: 4
    - lines_out:
      - L910
      sources_out:
      - S8
      min_fault_a: 350.11168173383095
      sGroup: 4
    - lines_out:
      - L78
      sources_out:
      - S8
      min_fault_a: 349.96512933595125
      sGroup: 4
    - lines_out:
      - L78
      sources_out: []
      min_fault_a: 349.96512933594994
      sGroup: 4
    - lines_out: []
      sources_out:
      - S8
      min_fault_a: 349.965119641662
      sGroup: 4
    - lines_out:
      - L914
      sources_out:
      - S8
      min_fault_a: 349.58827594992283
      sGroup: 4
    - lines_out:
      - L1213
      sources_out:
      - S8
      min_fault_a: 349.22184351436005
      sGroup: 4
    - lines_out:
      - L15
      sources_out:
      - S3
      min_fault_a: 347.0415987664874
      sGroup: 4
    - lines_out:
      - L1011
      sources_out:
      - S8
      min_fault_a: 346.6912724719834
      sGroup: 4
    - lines_out:
      - L612
      sources_out:
      - S8
      min_fault_a: 346.12713365309395
      sGroup: 4
    - lines_out:
      - L49
      sources_out:
      - S8
      min_fault_a: 346.07816790278054
      sGroup: 4
    - lines_out:
      - L1314
      sources_out:
      - S8
      min_fault_a: 346.05854795497095
      sGroup: 4
    - lines_out:
      - L49
      sources_out:
      - S1
      min_fault_a: 345.80550584240495
      sGroup: 4
    - lines_out:
      - L613
      sources_out:
      - S8
      min_fault_a: 345.75726421268797
      sGroup: 4
    - lines_out:
      - L34
      sources_out: []
      min_fault_a: 343.1596128272538
      sGroup: 5
    - lines_out:
      - L47
      sources_out:
      - S2
      min_fault_a: 339.6998024366236
      sGroup: 5
    - lines_out:
      - L611
      sources_out:
      - S1
      min_fault_a: 339.1228502477378
      sGroup: 5
    - lines_out:
      - L12
      sources_out:
      - S2
      min_fault_a: 338.75640460035214
      sGroup: 5
    - lines_out:
      - L49
      sources_out:
      - S6
      min_fault_a: 336.8726247265495
      sGroup: 5
    - lines_out:
      - L611
      sources_out:
      - S8
      min_fault_a: 335.5747684954915
      sGroup: 5
    - lines_out:
      - L611
      sources_out:
      - S6
      min_fault_a: 335.1355455274899
      sGroup: 5
    - lines_out:
      - L79
      sources_out:
      - S3
      min_fault_a: 334.5938077317118
      sGroup: 5
    - lines_out:
      - L1213
      sources_out:
      - S6
      min_fault_a: 334.22542205279376
      sGroup: 5
    - lines_out:
      - L47
      sources_out:
      - S8
      min_fault_a: 333.8978944789119
      sGroup: 5
    - lines_out:
      - L78
      sources_out:
      - S2
      min_fault_a: 333.27960398177026
      sGroup: 5
    - lines_out:
      - L613
      sources_out:
      - S6
      min_fault_a: 332.74219352242295
      sGroup: 5
    - lines_out:
      - L47
      sources_out:
      - S6
      min_fault_a: 331.67716833391887
      sGroup: 5
    - lines_out:
      - L24
      sources_out:
      - S8
      min_fault_a: 331.5519383979892
      sGroup: 5
    - lines_out: []
      sources_out:
      - S6
      min_fault_a: 331.3922450910897
      sGroup: 5
    - lines_out:
      - L612
      sources_out:
      - S6
      min_fault_a: 331.1346021899683
      sGroup: 5
    - lines_out:
      - L34
      sources_out:
      - S2
      min_fault_a: 330.78854929210416
      sGroup: 5
    - lines_out:
      - L12
      sources_out:
      - S8
      min_fault_a: 328.9197836514034
      sGroup: 5
    - lines_out:
      - L56
      sources_out:
      - S6
      min_fault_a: 326.4113948128866
      sGroup: 5
    - lines_out:
      - L914
      sources_out:
      - S3
      min_fault_a: 317.9226168487758
      sGroup: 5
    - lines_out:
      - L910
      sources_out:
      - S3
      min_fault_a: 317.743427564988
      sGroup: 5
    - lines_out: []
      sources_out:
      - S3
      min_fault_a: 317.27220299401154
      sGroup: 5
    - lines_out:
      - L1213
      sources_out:
      - S3
      min_fault_a: 316.8482278430957
      sGroup: 5
    - lines_out:
      - L613
      sources_out:
      - S3
      min_fault_a: 314.3259548530268
      sGroup: 5
    - lines_out:
      - L1011
      sources_out:
      - S3
      min_fault_a: 314.0937034658043
      sGroup: 5
    - lines_out:
      - L612
      sources_out:
      - S3
      min_fault_a: 313.9191816428435
      sGroup: 5
    - lines_out:
      - L1314
      sources_out:
      - S3
      min_fault_a: 312.99856605753695
      sGroup: 5
    - lines_out:
      - L49
      sources_out:
      - S3
      min_fault_a: 307.6197716732055
      sGroup: 5
    - lines_out:
      - L34
      sources_out:
      - S3
      min_fault_a: 305.5317906977435
      sGroup: 5
    - lines_out:
      - L611
      sources_out:
      - S3
      min_fault_a: 304.2934905315776
      sGroup: 5
    - lines_out:
      - L24
      sources_out:
      - S6
      min_fault_a: 302.7668325208646
      sGroup: 5
    - lines_out:
      - L23
      sources_out:
      - S3
      min_fault_a: 302.069981577411
      sGroup: 5
    - lines_out:
      - L47
      sources_out:
      - S1
      min_fault_a: 300.61731787636813
      sGroup: 5
    - lines_out:
      - L34
      sources_out:
      - S1
      min_fault_a: 298.7623096111875
      sGroup: 5
    - lines_out:
      - L24
      sources_out:
      - S3
      min_fault_a: 297.7549661652316
      sGroup: 5
    - lines_out:
      - L78
      sources_out:
      - S1
      min_fault_a: 297.0528087775789
      sGroup: 5
    - lines_out:
      - L12
      sources_out:
      - S6
      min_fault_a: 296.5505254722744
      sGroup: 5
    - lines_out:
      - L47
      sources_out:
      - S3
      min_fault_a: 294.38929366474906
      sGroup: 5
    - lines_out:
      - L34
      sources_out:
      - S8
      min_fault_a: 290.0614384984661
      sGroup: 5
    - lines_out:
      - L78
      sources_out:
      - S6
      min_fault_a: 288.37525036276764
      sGroup: 6
    - lines_out:
      - L78
      sources_out:
      - S3
      min_fault_a: 271.65576479435055
      sGroup: 6
    - lines_out:
      - L34
      sources_out:
      - S6
      min_fault_a: 266.2205858079667
      sGroup: 6
    - lines_out:
      - L12
      sources_out:
      - S3
      min_fault_a: 265.23575454940226
      sGroup: 6
  R47:
    relay: R47
    width_a: 100.0
    groups:
    - sGroup: 1
      lower_a: 908.1312184372565
      upper_a: 1008.1312184372565
      StrVal: 454.06560921862825
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 2
      lower_a: 808.1312184372565
      upper_a: 908.1312184372565
      StrVal: 404.06560921862825
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 3
      lower_a: 708.1312184372565
      upper_a: 808.1312184372565
      StrVal: 354.06560921862825
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 4
      lower_a: 608.1312184372565
      upper_a: 708.1312184372565
      StrVal: 304.06560921862825
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 5
      lower_a: 508.1312184372565
      upper_a: 608.1312184372565
      StrVal: 303.4010438286651
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 6
      lower_a: 408.1312184372565
      upper_a: 508.1312184372565
      StrVal: 303.4010438286651
      TmMult: 0.025
      curve: standard inverse/IEC
    selection:
    - lines_out:
      - L79
      sources_out:
      - S8
      min_fault_a: 1008.1312184372565
      sGroup: 1
    - lines_out:
      - L79
      sources_out:
      - S3
      min_fault_a: 984.3126438396139
      sGroup: 1
    - lines_out:
      - L79
      sources_out: []
      min_fault_a: 908.2838104552205
      sGroup: 1
    - lines_out:
      - L79
      sources_out:
      - S2
      min_fault_a: 894.5125548642839
      sGroup: 2
    - lines_out:
      - L49
      sources_out:
      - S6
      min_fault_a: 829.7511997405009
      sGroup: 2
    - lines_out:
      - L79
      sources_out:
      - S6
      min_fault_a: 825.9016772416572
      sGroup: 2
    - lines_out:
      - L56
      sources_out:
      - S6
      min_fault_a: 820.7290673712357
      sGroup: 2
    - lines_out:
      - L49
      sources_out:
      - S8
      min_fault_a: 809.2260703109318
      sGroup: 2
    - lines_out:
      - L78
      sources_out:
      - S6
      min_fault_a: 802.248314029289
      sGroup: 3
    - lines_out:
      - L34
      sources_out:
      - S6
      min_fault_a: 801.0922639291576
      sGroup: 3
    - lines_out:
      - L611
      sources_out:
      - S8
      min_fault_a: 786.6613446091858
      sGroup: 3
    - lines_out:
      - L34
      sources_out:
      - S8
      min_fault_a: 785.8407923576378
      sGroup: 3
    - lines_out:
      - L56
      sources_out:
      - S8
      min_fault_a: 781.6808257122052
      sGroup: 3
    - lines_out:
      - L23
      sources_out:
      - S8
      min_fault_a: 772.2669280862959
      sGroup: 3
    - lines_out:
      - L1314
      sources_out:
      - S8
      min_fault_a: 770.8974468904233
      sGroup: 3
    - lines_out:
      - L1011
      sources_out:
      - S8
      min_fault_a: 768.731722780334
      sGroup: 3
    - lines_out:
      - L25
      sources_out:
      - S8
      min_fault_a: 762.0122172012118
      sGroup: 3
    - lines_out:
      - L25
      sources_out:
      - S6
      min_fault_a: 758.8416629126438
      sGroup: 3
    - lines_out:
      - L23
      sources_out:
      - S6
      min_fault_a: 755.9959550644135
      sGroup: 3
    - lines_out:
      - L613
      sources_out:
      - S8
      min_fault_a: 755.7655163762486
      sGroup: 3
    - lines_out:
      - L914
      sources_out:
      - S8
      min_fault_a: 750.9842854941251
      sGroup: 3
    - lines_out:
      - L78
      sources_out:
      - S2
      min_fault_a: 748.2942576546424
      sGroup: 3
    - lines_out:
      - L611
      sources_out:
      - S6
      min_fault_a: 747.8338482382513
      sGroup: 3
    - lines_out:
      - L612
      sources_out:
      - S8
      min_fault_a: 746.9299371272907
      sGroup: 3
    - lines_out:
      - L49
      sources_out:
      - S2
      min_fault_a: 745.1749205140657
      sGroup: 3
    - lines_out:
      - L23
      sources_out:
      - S2
      min_fault_a: 744.8608405712341
      sGroup: 3
    - lines_out:
      - L1213
      sources_out:
      - S8
      min_fault_a: 743.9428662318038
      sGroup: 3
    - lines_out: []
      sources_out:
      - S8
      min_fault_a: 742.4836882744355
      sGroup: 3
    - lines_out:
      - L78
      sources_out:
      - S8
      min_fault_a: 742.4836634847727
      sGroup: 3
    - lines_out:
      - L78
      sources_out: []
      min_fault_a: 742.4836634847651
      sGroup: 3
    - lines_out:
      - L910
      sources_out:
      - S8
      min_fault_a: 742.2137912786209
      sGroup: 3
    - lines_out:
      - L79
      sources_out:
      - S1
      min_fault_a: 740.5424788814444
      sGroup: 3
    - lines_out:
      - L613
      sources_out:
      - S6
      min_fault_a: 740.4188341880567
      sGroup: 3
    - lines_out:
      - L49
      sources_out: []
      min_fault_a: 739.547338679175
      sGroup: 3
    - lines_out:
      - L612
      sources_out:
      - S6
      min_fault_a: 738.626827670963
      sGroup: 3
    - lines_out: []
      sources_out:
      - S6
      min_fault_a: 736.7707750794607
      sGroup: 3
    - lines_out:
      - L1213
      sources_out:
      - S6
      min_fault_a: 736.7546406596082
      sGroup: 3
    - lines_out:
      - L1011
      sources_out:
      - S6
      min_fault_a: 734.4885480856866
      sGroup: 3
    - lines_out:
      - L1314
      sources_out:
      - S6
      min_fault_a: 734.1026309794772
      sGroup: 3
    - lines_out:
      - L34
      sources_out: []
      min_fault_a: 724.0153741791459
      sGroup: 3
    - lines_out:
      - L611
      sources_out: []
      min_fault_a: 723.5567989852786
      sGroup: 3
    - lines_out:
      - L611
      sources_out:
      - S2
      min_fault_a: 723.4004661806089
      sGroup: 3
    - lines_out:
      - L56
      sources_out:
      - S2
      min_fault_a: 721.5336127679226
      sGroup: 3
    - lines_out:
      - L914
      sources_out:
      - S6
      min_fault_a: 716.6122115659599
      sGroup: 3
    - lines_out:
      - L910
      sources_out:
      - S6
      min_fault_a: 714.9826745863363
      sGroup: 3
    - lines_out:
      - L78
      sources_out:
      - S3
      min_fault_a: 713.9359798056254
      sGroup: 3
    - lines_out:
      - L23
      sources_out: []
      min_fault_a: 711.8666376098079
      sGroup: 3
    - lines_out:
      - L56
      sources_out: []
      min_fault_a: 708.5100434694056
      sGroup: 3
    - lines_out:
      - L1314
      sources_out:
      - S2
      min_fault_a: 707.261757069622
      sGroup: 4
    - lines_out:
      - L1314
      sources_out: []
      min_fault_a: 705.4441293616686
      sGroup: 4
    - lines_out:
      - L56
      sources_out:
      - S3
      min_fault_a: 703.96669486636
      sGroup: 4
    - lines_out:
      - L1011
      sources_out:
      - S2
      min_fault_a: 703.0896402289738
      sGroup: 4
    - lines_out:
      - L1011
      sources_out: []
      min_fault_a: 701.8332500505259
      sGroup: 4
    - lines_out:
      - L25
      sources_out: []
      min_fault_a: 699.7500089001078
      sGroup: 4
    - lines_out:
      - L613
      sources_out:
      - S2
      min_fault_a: 698.4939946986574
      sGroup: 4
    - lines_out:
      - L49
      sources_out:
      - S3
      min_fault_a: 695.6976472733321
      sGroup: 4
    - lines_out:
      - L613
      sources_out: []
      min_fault_a: 695.0875298295007
      sGroup: 4
    - lines_out:
      - L611
      sources_out:
      - S3
      min_fault_a: 694.4651571027676
      sGroup: 4
    - lines_out:
      - L34
      sources_out:
      - S2
      min_fault_a: 693.2690144656409
      sGroup: 4
    - lines_out:
      - L12
      sources_out:
      - S8
      min_fault_a: 691.7841867237216
      sGroup: 4
    - lines_out:
      - L15
      sources_out:
      - S8
      min_fault_a: 690.8038185394967
      sGroup: 4
    - lines_out:
      - L612
      sources_out:
      - S2
      min_fault_a: 690.467393366468
      sGroup: 4
    - lines_out:
      - L914
      sources_out:
      - S2
      min_fault_a: 688.5828344742737
      sGroup: 4
    - lines_out:
      - L612
      sources_out: []
      min_fault_a: 688.2278743661951
      sGroup: 4
    - lines_out:
      - L25
      sources_out:
      - S2
      min_fault_a: 687.7253048635713
      sGroup: 4
    - lines_out:
      - L1213
      sources_out:
      - S2
      min_fault_a: 687.6657072799532
      sGroup: 4
    - lines_out:
      - L1314
      sources_out:
      - S3
      min_fault_a: 686.3774037111714
      sGroup: 4
    - lines_out: []
      sources_out:
      - S2
      min_fault_a: 686.308654479185
      sGroup: 4
    - lines_out:
      - L914
      sources_out: []
      min_fault_a: 685.4725837972226
      sGroup: 4
    - lines_out:
      - L1213
      sources_out: []
      min_fault_a: 685.2521598020822
      sGroup: 4
    - lines_out: []
      sources_out: []
      min_fault_a: 682.4424515899583
      sGroup: 4
    - lines_out:
      - L910
      sources_out:
      - S2
      min_fault_a: 681.4429538850062
      sGroup: 4
    - lines_out:
      - L1011
      sources_out:
      - S3
      min_fault_a: 679.5326287297536
      sGroup: 4
    - lines_out:
      - L910
      sources_out: []
      min_fault_a: 678.0879531300525
      sGroup: 4
    - lines_out:
      - L914
      sources_out:
      - S3
      min_fault_a: 670.3619862325962
      sGroup: 4
    - lines_out:
      - L613
      sources_out:
      - S3
      min_fault_a: 665.0731322075311
      sGroup: 4
    - lines_out:
      - L910
      sources_out:
      - S3
      min_fault_a: 661.3111309472926
      sGroup: 4
    - lines_out:
      - L49
      sources_out:
      - S1
      min_fault_a: 655.6292257314946
      sGroup: 4
    - lines_out:
      - L612
      sources_out:
      - S3
      min_fault_a: 654.4684264776396
      sGroup: 4
    - lines_out:
      - L1213
      sources_out:
      - S3
      min_fault_a: 651.925066012556
      sGroup: 4
    - lines_out: []
      sources_out:
      - S3
      min_fault_a: 649.7393969765237
      sGroup: 4
    - lines_out:
      - L24
      sources_out:
      - S8
      min_fault_a: 648.7969160732048
      sGroup: 4
    - lines_out:
      - L12
      sources_out:
      - S6
      min_fault_a: 645.2664288536915
      sGroup: 4
    - lines_out:
      - L24
      sources_out:
      - S6
      min_fault_a: 638.7365968815601
      sGroup: 4
    - lines_out:
      - L611
      sources_out:
      - S1
      min_fault_a: 637.1895205290906
      sGroup: 4
    - lines_out:
      - L12
      sources_out: []
      min_fault_a: 637.1633168831271
      sGroup: 4
    - lines_out:
      - L25
      sources_out:
      - S3
      min_fault_a: 633.9566759835873
      sGroup: 4
    - lines_out:
      - L45
      sources_out:
      - S8
      min_fault_a: 632.8280571959529
      sGroup: 4
    - lines_out:
      - L15
      sources_out: []
      min_fault_a: 628.3298834263528
      sGroup: 4
    - lines_out:
      - L15
      sources_out:
      - S6
      min_fault_a: 627.9417004150846
      sGroup: 4
    - lines_out:
      - L25
      sources_out:
      - S1
      min_fault_a: 625.467339302939
      sGroup: 4
    - lines_out:
      - L613
      sources_out:
      - S1
      min_fault_a: 622.7764020704136
      sGroup: 4
    - lines_out:
      - L612
      sources_out:
      - S1
      min_fault_a: 617.3929427666892
      sGroup: 4
    - lines_out:
      - L12
      sources_out:
      - S1
      min_fault_a: 616.5548630563446
      sGroup: 4
    - lines_out:
      - L15
      sources_out:
      - S1
      min_fault_a: 616.5526850985835
      sGroup: 4
    - lines_out:
      - L1011
      sources_out:
      - S1
      min_fault_a: 611.6282684542082
      sGroup: 4
    - lines_out:
      - L1314
      sources_out:
      - S1
      min_fault_a: 611.6229091775026
      sGroup: 4
    - lines_out:
      - L1213
      sources_out:
      - S1
      min_fault_a: 611.6026605478085
      sGroup: 4
    - lines_out: []
      sources_out:
      - S1
      min_fault_a: 611.0138546202909
      sGroup: 4
    - lines_out:
      - L23
      sources_out:
      - S1
      min_fault_a: 610.7232593554161
      sGroup: 4
    - lines_out:
      - L23
      sources_out:
      - S3
      min_fault_a: 608.4002563645907
      sGroup: 4
    - lines_out:
      - L78
      sources_out:
      - S1
      min_fault_a: 607.3758977291467
      sGroup: 5
    - lines_out:
      - L45
      sources_out:
      - S6
      min_fault_a: 604.9986075954602
      sGroup: 5
    - lines_out:
      - L24
      sources_out:
      - S3
      min_fault_a: 604.5209809460569
      sGroup: 5
    - lines_out:
      - L34
      sources_out:
      - S3
      min_fault_a: 597.749325868978
      sGroup: 5
    - lines_out:
      - L15
      sources_out:
      - S2
      min_fault_a: 594.0120662106755
      sGroup: 5
    - lines_out:
      - L24
      sources_out: []
      min_fault_a: 590.5225825631238
      sGroup: 5
    - lines_out:
      - L914
      sources_out:
      - S1
      min_fault_a: 587.5483587585301
      sGroup: 5
    - lines_out:
      - L56
      sources_out:
      - S1
      min_fault_a: 584.9415407419419
      sGroup: 5
    - lines_out:
      - L910
      sources_out:
      - S1
      min_fault_a: 581.1379146342143
      sGroup: 5
    - lines_out:
      - L12
      sources_out:
      - S2
      min_fault_a: 580.5478920747152
      sGroup: 5
    - lines_out:
      - L45
      sources_out: []
      min_fault_a: 578.3845988133723
      sGroup: 5
    - lines_out:
      - L24
      sources_out:
      - S2
      min_fault_a: 569.9393626159622
      sGroup: 5
    - lines_out:
      - L45
      sources_out:
      - S1
      min_fault_a: 566.6544681536528
      sGroup: 5
    - lines_out:
      - L24
      sources_out:
      - S1
      min_fault_a: 559.6729646872354
      sGroup: 5
    - lines_out:
      - L45
      sources_out:
      - S2
      min_fault_a: 551.0189803293775
      sGroup: 5
    - lines_out:
      - L15
      sources_out:
      - S3
      min_fault_a: 535.1649682299177
      sGroup: 5
    - lines_out:
      - L45
      sources_out:
      - S3
      min_fault_a: 510.6935487706944
      sGroup: 5
    - lines_out:
      - L12
      sources_out:
      - S3
      min_fault_a: 494.7915565818812
      sGroup: 6
    - lines_out:
      - L34
      sources_out:
      - S1
      min_fault_a: 492.0144372831376
      sGroup: 6
  R49:
    relay: R49
    width_a: 75.0
    groups:
    - sGroup: 1
      lower_a: 705.5095956083392
      upper_a: 780.5095956083392
      StrVal: 472.1639835618463
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 2
      lower_a: 630.5095956083392
      upper_a: 705.5095956083392
      StrVal: 472.1639835618463
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 3
      lower_a: 555.5095956083392
      upper_a: 630.5095956083392
      StrVal: 472.1639835618463
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 4
      lower_a: 480.50959560833917
      upper_a: 555.5095956083392
      StrVal: 472.1639835618463
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 5
      lower_a: 405.50959560833917
      upper_a: 480.50959560833917
      StrVal: 405.50959560833917
      TmMult: 0.025
      curve: standard inverse/IEC
    selection:
    - lines_out:
      - L79
      sources_out:
      - S6
      min_fault_a: 780.5095956083392
      sGroup: 1
    - lines_out:
      - L79
      sources_out: []
      min_fault_a: 691.2104759692166
      sGroup: 2
    - lines_out:
      - L79
      sources_out:
      - S2
      min_fault_a: 631.7826912143995
      sGroup: 2
    - lines_out:
      - L47
      sources_out:
      - S6
      min_fault_a: 631.6287045890365
      sGroup: 2
    - lines_out:
      - L79
      sources_out:
      - S8
      min_fault_a: 617.306523554414
      sGroup: 3
    - lines_out:
      - L79
      sources_out:
      - S1
      min_fault_a: 612.4947394975588
      sGroup: 3
    - lines_out:
      - L47
      sources_out:
      - S8
      min_fault_a: 599.2135405372961
      sGroup: 3
    - lines_out:
      - L79
      sources_out:
      - S3
      min_fault_a: 594.6983226509996
      sGroup: 3
    - lines_out:
      - L47
      sources_out: []
      min_fault_a: 550.2510931172056
      sGroup: 4
    - lines_out:
      - L47
      sources_out:
      - S2
      min_fault_a: 503.4948158933502
      sGroup: 4
    - lines_out:
      - L56
      sources_out:
      - S6
      min_fault_a: 472.89244740405127
      sGroup: 5
  R51:
    relay: R51
    width_a: 65.0
    groups:
    - sGroup: 1
      lower_a: 625.5715295123424
      upper_a: 690.5715295123424
      StrVal: 485.7758230803534
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 2
      lower_a: 560.5715295123424
      upper_a: 625.5715295123424
      StrVal: 485.7758230803534
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 3
      lower_a: 495.5715295123424
      upper_a: 560.5715295123424
      StrVal: 485.7758230803534
      TmMult: 0.025
      curve: standard inverse/IEC
    selection:
    - lines_out:
      - L12
      sources_out: []
      min_fault_a: 690.5715295123424
      sGroup: 1
    - lines_out:
      - L12
      sources_out:
      - S1
      min_fault_a: 677.8796483120856
      sGroup: 1
    - lines_out:
      - L12
      sources_out:
      - S8
      min_fault_a: 585.1692000767491
      sGroup: 2
    - lines_out:
      - L12
      sources_out:
      - S2
      min_fault_a: 509.7210128829874
      sGroup: 3
  R52:
    relay: R52
    width_a: 55.0
    groups:
    - sGroup: 1
      lower_a: 528.7972621580549
      upper_a: 583.7972621580549
      StrVal: 379.3092911820344
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 2
      lower_a: 473.7972621580549
      upper_a: 528.7972621580549
      StrVal: 379.3092911820344
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 3
      lower_a: 418.7972621580549
      upper_a: 473.7972621580549
      StrVal: 379.3092911820344
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 4
      lower_a: 363.7972621580549
      upper_a: 418.7972621580549
      StrVal: 363.7972621580549
      TmMult: 0.025
      curve: standard inverse/IEC
    selection:
    - lines_out:
      - L24
      sources_out:
      - S2
      min_fault_a: 583.7972621580549
      sGroup: 1
    - lines_out:
      - L23
      sources_out:
      - S2
      min_fault_a: 568.4162781829084
      sGroup: 1
    - lines_out:
      - L24
      sources_out:
      - S3
      min_fault_a: 554.1981201502468
      sGroup: 1
    - lines_out:
      - L24
      sources_out: []
      min_fault_a: 541.2242834287867
      sGroup: 1
    - lines_out:
      - L23
      sources_out: []
      min_fault_a: 530.5932395550994
      sGroup: 1
    - lines_out:
      - L12
      sources_out:
      - S2
      min_fault_a: 524.6642579937158
      sGroup: 2
    - lines_out:
      - L45
      sources_out:
      - S2
      min_fault_a: 524.2307532619797
      sGroup: 2
    - lines_out:
      - L45
      sources_out:
      - S3
      min_fault_a: 510.9790324809128
      sGroup: 2
    - lines_out:
      - L12
      sources_out:
      - S3
      min_fault_a: 503.1438444427653
      sGroup: 2
    - lines_out:
      - L47
      sources_out:
      - S2
      min_fault_a: 498.7832098870671
      sGroup: 2
    - lines_out:
      - L24
      sources_out:
      - S8
      min_fault_a: 498.51678545703373
      sGroup: 2
    - lines_out:
      - L611
      sources_out:
      - S2
      min_fault_a: 493.47012566934757
      sGroup: 2
    - lines_out:
      - L1314
      sources_out:
      - S2
      min_fault_a: 492.419576706149
      sGroup: 2
    - lines_out:
      - L23
      sources_out:
      - S8
      min_fault_a: 491.01856250335396
      sGroup: 2
    - lines_out:
      - L1011
      sources_out:
      - S2
      min_fault_a: 489.8440420584841
      sGroup: 2
    - lines_out:
      - L34
      sources_out:
      - S3
      min_fault_a: 487.46319420668607
      sGroup: 2
    - lines_out:
      - L914
      sources_out:
      - S2
      min_fault_a: 483.69410193082973
      sGroup: 2
    - lines_out:
      - L613
      sources_out:
      - S2
      min_fault_a: 482.8237367974275
      sGroup: 2
    - lines_out:
      - L49
      sources_out:
      - S2
      min_fault_a: 481.21812094407966
      sGroup: 2
    - lines_out:
      - L45
      sources_out: []
      min_fault_a: 480.97195997376224
      sGroup: 2
    - lines_out:
      - L23
      sources_out:
      - S3
      min_fault_a: 479.75379564154326
      sGroup: 2
    - lines_out:
      - L1213
      sources_out:
      - S2
      min_fault_a: 479.6529673931157
      sGroup: 2
    - lines_out:
      - L910
      sources_out:
      - S2
      min_fault_a: 479.3285773372028
      sGroup: 2
    - lines_out:
      - L612
      sources_out:
      - S2
      min_fault_a: 479.0704162350782
      sGroup: 2
    - lines_out:
      - L79
      sources_out:
      - S2
      min_fault_a: 479.0577465247289
      sGroup: 2
    - lines_out: []
      sources_out:
      - S2
      min_fault_a: 479.01449959426316
      sGroup: 2
    - lines_out:
      - L45
      sources_out:
      - S8
      min_fault_a: 478.06346772271354
      sGroup: 2
    - lines_out:
      - L47
      sources_out:
      - S3
      min_fault_a: 477.6373342983587
      sGroup: 2
    - lines_out:
      - L34
      sources_out:
      - S2
      min_fault_a: 476.0156200608857
      sGroup: 2
    - lines_out:
      - L78
      sources_out:
      - S2
      min_fault_a: 469.63841186696123
      sGroup: 3
    - lines_out:
      - L611
      sources_out:
      - S3
      min_fault_a: 465.1570981985018
      sGroup: 3
    - lines_out:
      - L1314
      sources_out:
      - S3
      min_fault_a: 463.6505586899929
      sGroup: 3
    - lines_out:
      - L47
      sources_out: []
      min_fault_a: 463.5023846113248
      sGroup: 3
    - lines_out:
      - L1011
      sources_out:
      - S3
      min_fault_a: 460.95002030863435
      sGroup: 3
    - lines_out:
      - L611
      sources_out: []
      min_fault_a: 456.6940845814196
      sGroup: 3
    - lines_out:
      - L1314
      sources_out: []
      min_fault_a: 456.44791155565275
      sGroup: 3
    - lines_out:
      - L1011
      sources_out: []
      min_fault_a: 454.5720143417397
      sGroup: 3
    - lines_out:
      - L12
      sources_out:
      - S8
      min_fault_a: 454.26171543695216
      sGroup: 3
    - lines_out:
      - L613
      sources_out:
      - S3
      min_fault_a: 453.75172619639073
      sGroup: 3
    - lines_out:
      - L914
      sources_out:
      - S3
      min_fault_a: 452.8607672688724
      sGroup: 3
    - lines_out:
      - L23
      sources_out:
      - S6
      min_fault_a: 452.5330036664947
      sGroup: 3
    - lines_out:
      - L79
      sources_out:
      - S3
      min_fault_a: 452.1848816421897
      sGroup: 3
    - lines_out:
      - L611
      sources_out:
      - S8
      min_fault_a: 451.36048414408174
      sGroup: 3
    - lines_out:
      - L49
      sources_out:
      - S3
      min_fault_a: 451.23058827829095
      sGroup: 3
    - lines_out:
      - L1314
      sources_out:
      - S8
      min_fault_a: 450.17497043609427
      sGroup: 3
    - lines_out:
      - L1213
      sources_out:
      - S3
      min_fault_a: 449.68386150363784
      sGroup: 3
    - lines_out:
      - L612
      sources_out:
      - S3
      min_fault_a: 449.5205578669477
      sGroup: 3
    - lines_out: []
      sources_out:
      - S3
      min_fault_a: 449.43578645254314
      sGroup: 3
    - lines_out:
      - L910
      sources_out:
      - S3
      min_fault_a: 448.86753857592174
      sGroup: 3
    - lines_out:
      - L914
      sources_out: []
      min_fault_a: 447.6649104080408
      sGroup: 3
    - lines_out:
      - L613
      sources_out: []
      min_fault_a: 447.27793042948457
      sGroup: 3
    - lines_out:
      - L1011
      sources_out:
      - S8
      min_fault_a: 446.88915947989454
      sGroup: 3
    - lines_out:
      - L56
      sources_out:
      - S2
      min_fault_a: 445.3871145101887
      sGroup: 3
    - lines_out:
      - L49
      sources_out: []
      min_fault_a: 444.3800323447986
      sGroup: 3
    - lines_out:
      - L1213
      sources_out: []
      min_fault_a: 444.16261753894076
      sGroup: 3
    - lines_out:
      - L78
      sources_out:
      - S3
      min_fault_a: 443.9063226856419
      sGroup: 3
    - lines_out:
      - L79
      sources_out: []
      min_fault_a: 443.26065884719424
      sGroup: 3
    - lines_out:
      - L910
      sources_out: []
      min_fault_a: 443.0590342006076
      sGroup: 3
    - lines_out:
      - L612
      sources_out: []
      min_fault_a: 442.6852608381236
      sGroup: 3
    - lines_out: []
      sources_out: []
      min_fault_a: 442.63824123312384
      sGroup: 3
    - lines_out:
      - L12
      sources_out: []
      min_fault_a: 442.32842509266374
      sGroup: 3
    - lines_out:
      - L613
      sources_out:
      - S8
      min_fault_a: 440.08349597785735
      sGroup: 3
    - lines_out:
      - L914
      sources_out:
      - S8
      min_fault_a: 439.641218986984
      sGroup: 3
    - lines_out:
      - L47
      sources_out:
      - S8
      min_fault_a: 438.707003677126
      sGroup: 3
    - lines_out:
      - L45
      sources_out:
      - S6
      min_fault_a: 438.54714732656623
      sGroup: 3
    - lines_out:
      - L34
      sources_out: []
      min_fault_a: 437.61754774649324
      sGroup: 3
    - lines_out:
      - L12
      sources_out:
      - S6
      min_fault_a: 437.30951993658874
      sGroup: 3
    - lines_out:
      - L49
      sources_out:
      - S8
      min_fault_a: 436.0375201687668
      sGroup: 3
    - lines_out:
      - L1213
      sources_out:
      - S8
      min_fault_a: 435.90021419898073
      sGroup: 3
    - lines_out:
      - L612
      sources_out:
      - S8
      min_fault_a: 435.7377932866236
      sGroup: 3
    - lines_out:
      - L910
      sources_out:
      - S8
      min_fault_a: 434.6653479547979
      sGroup: 3
    - lines_out: []
      sources_out:
      - S8
      min_fault_a: 434.2829391959791
      sGroup: 3
    - lines_out:
      - L78
      sources_out:
      - S8
      min_fault_a: 434.28293778120997
      sGroup: 3
    - lines_out:
      - L78
      sources_out: []
      min_fault_a: 434.2829377812085
      sGroup: 3
    - lines_out:
      - L79
      sources_out:
      - S8
      min_fault_a: 433.5757631410042
      sGroup: 3
    - lines_out:
      - L24
      sources_out:
      - S6
      min_fault_a: 430.2297636799203
      sGroup: 3
    - lines_out:
      - L56
      sources_out:
      - S3
      min_fault_a: 427.911125601989
      sGroup: 3
    - lines_out:
      - L56
      sources_out:
      - S8
      min_fault_a: 420.3074958338189
      sGroup: 3
    - lines_out:
      - L34
      sources_out:
      - S8
      min_fault_a: 418.3260278261111
      sGroup: 4
    - lines_out:
      - L47
      sources_out:
      - S6
      min_fault_a: 408.5874703165994
      sGroup: 4
    - lines_out:
      - L56
      sources_out: []
      min_fault_a: 406.78901638315017
      sGroup: 4
    - lines_out:
      - L56
      sources_out:
      - S6
      min_fault_a: 402.47647865897494
      sGroup: 4
    - lines_out:
      - L1314
      sources_out:
      - S6
      min_fault_a: 388.9307752632856
      sGroup: 4
    - lines_out:
      - L1011
      sources_out:
      - S6
      min_fault_a: 388.2952806176436
      sGroup: 4
    - lines_out:
      - L611
      sources_out:
      - S6
      min_fault_a: 387.4937570881087
      sGroup: 4
    - lines_out:
      - L79
      sources_out:
      - S6
      min_fault_a: 387.1884533612694
      sGroup: 4
    - lines_out:
      - L914
      sources_out:
      - S6
      min_fault_a: 384.82845595144283
      sGroup: 4
    - lines_out:
      - L613
      sources_out:
      - S6
      min_fault_a: 384.67639466189866
      sGroup: 4
    - lines_out:
      - L1213
      sources_out:
      - S6
      min_fault_a: 383.98015900198783
      sGroup: 4
    - lines_out:
      - L612
      sources_out:
      - S6
      min_fault_a: 383.79649396817086
      sGroup: 4
    - lines_out: []
      sources_out:
      - S6
      min_fault_a: 383.6769988812432
      sGroup: 4
    - lines_out:
      - L910
      sources_out:
      - S6
      min_fault_a: 382.754666901549
      sGroup: 4
  R54:
    relay: R54
    width_a: 55.0
    groups:
    - sGroup: 1
      lower_a: 513.8245015497649
      upper_a: 568.8245015497649
      StrVal: 256.91225077488247
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 2
      lower_a: 458.82450154976493
      upper_a: 513.8245015497649
      StrVal: 229.41225077488247
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 3
      lower_a: 403.82450154976493
      upper_a: 458.82450154976493
      StrVal: 205.58405576365305
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 4
      lower_a: 348.82450154976493
      upper_a: 403.82450154976493
      StrVal: 205.58405576365305
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 5
      lower_a: 293.82450154976493
      upper_a: 348.82450154976493
      StrVal: 205.58405576365305
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 6
      lower_a: 238.82450154976493
      upper_a: 293.82450154976493
      StrVal: 205.58405576365305
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 7
      lower_a: 183.82450154976493
      upper_a: 238.82450154976493
      StrVal: 183.82450154976493
      TmMult: 0.025
      curve: standard inverse/IEC
    selection:
    - lines_out:
      - L56
      sources_out:
      - S6
      min_fault_a: 568.8245015497649
      sGroup: 1
    - lines_out:
      - L24
      sources_out:
      - S3
      min_fault_a: 544.5485255613577
      sGroup: 1
    - lines_out:
      - L24
      sources_out:
      - S6
      min_fault_a: 531.4978893063347
      sGroup: 1
    - lines_out:
      - L24
      sources_out:
      - S8
      min_fault_a: 528.2670857824754
      sGroup: 1
    - lines_out:
      - L34
      sources_out:
      - S8
      min_fault_a: 526.6728656324075
      sGroup: 1
    - lines_out:
      - L24
      sources_out:
      - S2
      min_fault_a: 524.6435786063773
      sGroup: 1
    - lines_out:
      - L34
      sources_out:
      - S6
      min_fault_a: 524.2711351485992
      sGroup: 1
    - lines_out:
      - L23
      sources_out:
      - S3
      min_fault_a: 523.2437819466879
      sGroup: 1
    - lines_out:
      - L34
      sources_out:
      - S2
      min_fault_a: 522.7043910839876
      sGroup: 1
    - lines_out:
      - L611
      sources_out:
      - S3
      min_fault_a: 521.548975657273
      sGroup: 1
    - lines_out:
      - L1314
      sources_out:
      - S3
      min_fault_a: 517.2565404718974
      sGroup: 1
    - lines_out:
      - L47
      sources_out:
      - S3
      min_fault_a: 516.9021417880655
      sGroup: 1
    - lines_out:
      - L78
      sources_out:
      - S3
      min_fault_a: 513.8474134803955
      sGroup: 1
    - lines_out:
      - L56
      sources_out:
      - S3
      min_fault_a: 511.6554465525513
      sGroup: 2
    - lines_out:
      - L1011
      sources_out:
      - S3
      min_fault_a: 511.3133618009066
      sGroup: 2
    - lines_out:
      - L611
      sources_out:
      - S8
      min_fault_a: 508.1965722399301
      sGroup: 2
    - lines_out:
      - L1314
      sources_out:
      - S8
      min_fault_a: 502.90782152031665
      sGroup: 2
    - lines_out:
      - L34
      sources_out:
      - S3
      min_fault_a: 502.410992539864
      sGroup: 2
    - lines_out:
      - L611
      sources_out:
      - S2
      min_fault_a: 502.16518838217286
      sGroup: 2
    - lines_out:
      - L914
      sources_out:
      - S3
      min_fault_a: 502.1177872319931
      sGroup: 2
    - lines_out:
      - L47
      sources_out:
      - S2
      min_fault_a: 500.8985858885368
      sGroup: 2
    - lines_out:
      - L56
      sources_out:
      - S8
      min_fault_a: 500.87455239630685
      sGroup: 2
    - lines_out:
      - L49
      sources_out:
      - S3
      min_fault_a: 499.24135529932886
      sGroup: 2
    - lines_out:
      - L613
      sources_out:
      - S3
      min_fault_a: 498.5922845851482
      sGroup: 2
    - lines_out:
      - L1011
      sources_out:
      - S8
      min_fault_a: 497.85247750685454
      sGroup: 2
    - lines_out:
      - L1314
      sources_out:
      - S2
      min_fault_a: 497.766550164903
      sGroup: 2
    - lines_out:
      - L25
      sources_out:
      - S3
      min_fault_a: 495.6577880055244
      sGroup: 2
    - lines_out:
      - L34
      sources_out: []
      min_fault_a: 495.4829150304005
      sGroup: 2
    - lines_out:
      - L78
      sources_out:
      - S2
      min_fault_a: 494.80396922747457
      sGroup: 2
    - lines_out:
      - L910
      sources_out:
      - S3
      min_fault_a: 494.24009464456236
      sGroup: 2
    - lines_out:
      - L1011
      sources_out:
      - S2
      min_fault_a: 492.084110849014
      sGroup: 2
    - lines_out:
      - L78
      sources_out:
      - S6
      min_fault_a: 491.9390943411333
      sGroup: 2
    - lines_out:
      - L24
      sources_out: []
      min_fault_a: 491.1129185019637
      sGroup: 2
    - lines_out:
      - L612
      sources_out:
      - S3
      min_fault_a: 490.8346668659086
      sGroup: 2
    - lines_out:
      - L56
      sources_out:
      - S2
      min_fault_a: 489.89788037744233
      sGroup: 2
    - lines_out:
      - L1213
      sources_out:
      - S3
      min_fault_a: 489.5540002038728
      sGroup: 2
    - lines_out:
      - L47
      sources_out:
      - S6
      min_fault_a: 489.16898462763515
      sGroup: 2
    - lines_out:
      - L914
      sources_out:
      - S8
      min_fault_a: 488.82670384840964
      sGroup: 2
    - lines_out: []
      sources_out:
      - S3
      min_fault_a: 487.21524851094614
      sGroup: 2
    - lines_out:
      - L47
      sources_out:
      - S8
      min_fault_a: 485.5516106579202
      sGroup: 2
    - lines_out:
      - L613
      sources_out:
      - S8
      min_fault_a: 484.0275138473704
      sGroup: 2
    - lines_out:
      - L914
      sources_out:
      - S2
      min_fault_a: 483.72384450758807
      sGroup: 2
    - lines_out:
      - L910
      sources_out:
      - S8
      min_fault_a: 480.8354700142825
      sGroup: 2
    - lines_out:
      - L49
      sources_out:
      - S8
      min_fault_a: 480.42386942811936
      sGroup: 2
    - lines_out:
      - L49
      sources_out:
      - S2
      min_fault_a: 480.27528215274106
      sGroup: 2
    - lines_out:
      - L611
      sources_out: []
      min_fault_a: 480.120270933473
      sGroup: 2
    - lines_out:
      - L613
      sources_out:
      - S2
      min_fault_a: 480.0093368396449
      sGroup: 2
    - lines_out:
      - L611
      sources_out:
      - S6
      min_fault_a: 479.9521134264487
      sGroup: 2
    - lines_out:
      - L79
      sources_out:
      - S3
      min_fault_a: 478.15358302213997
      sGroup: 2
    - lines_out:
      - L612
      sources_out:
      - S8
      min_fault_a: 477.01872463052894
      sGroup: 2
    - lines_out:
      - L1314
      sources_out:
      - S6
      min_fault_a: 475.7251900921613
      sGroup: 2
    - lines_out:
      - L47
      sources_out: []
      min_fault_a: 475.1455798304956
      sGroup: 2
    - lines_out:
      - L910
      sources_out:
      - S2
      min_fault_a: 475.0320919480632
      sGroup: 2
    - lines_out:
      - L23
      sources_out:
      - S8
      min_fault_a: 475.02326222862706
      sGroup: 2
    - lines_out:
      - L1213
      sources_out:
      - S8
      min_fault_a: 474.8684499754841
      sGroup: 2
    - lines_out:
      - L1314
      sources_out: []
      min_fault_a: 474.2775434251306
      sGroup: 2
    - lines_out:
      - L25
      sources_out:
      - S2
      min_fault_a: 473.8821158447756
      sGroup: 2
    - lines_out:
      - L1011
      sources_out:
      - S6
      min_fault_a: 473.77450966131437
      sGroup: 2
    - lines_out: []
      sources_out:
      - S8
      min_fault_a: 472.5068475240108
      sGroup: 2
    - lines_out:
      - L78
      sources_out: []
      min_fault_a: 472.50683684147594
      sGroup: 2
    - lines_out:
      - L78
      sources_out:
      - S8
      min_fault_a: 472.5068368414755
      sGroup: 2
    - lines_out:
      - L612
      sources_out:
      - S2
      min_fault_a: 472.3968246567921
      sGroup: 2
    - lines_out:
      - L79
      sources_out:
      - S8
      min_fault_a: 470.5027490917868
      sGroup: 2
    - lines_out:
      - L1213
      sources_out:
      - S2
      min_fault_a: 470.360700734054
      sGroup: 2
    - lines_out:
      - L23
      sources_out:
      - S2
      min_fault_a: 470.2784711068975
      sGroup: 2
    - lines_out:
      - L914
      sources_out:
      - S6
      min_fault_a: 469.8451660345105
      sGroup: 2
    - lines_out:
      - L23
      sources_out:
      - S6
      min_fault_a: 469.46109390107716
      sGroup: 2
    - lines_out:
      - L613
      sources_out:
      - S6
      min_fault_a: 469.19997189323857
      sGroup: 2
    - lines_out:
      - L1011
      sources_out: []
      min_fault_a: 468.77153337512567
      sGroup: 2
    - lines_out: []
      sources_out:
      - S2
      min_fault_a: 468.082193682344
      sGroup: 2
    - lines_out:
      - L910
      sources_out:
      - S6
      min_fault_a: 467.4372719107835
      sGroup: 2
    - lines_out:
      - L612
      sources_out:
      - S6
      min_fault_a: 466.3498343637181
      sGroup: 2
    - lines_out:
      - L25
      sources_out:
      - S8
      min_fault_a: 465.0002847471307
      sGroup: 2
    - lines_out:
      - L49
      sources_out:
      - S6
      min_fault_a: 464.9438902332207
      sGroup: 2
    - lines_out:
      - L1213
      sources_out:
      - S6
      min_fault_a: 464.9239368453861
      sGroup: 2
    - lines_out: []
      sources_out:
      - S6
      min_fault_a: 464.1145540277888
      sGroup: 2
    - lines_out:
      - L56
      sources_out: []
      min_fault_a: 461.33635335135926
      sGroup: 2
    - lines_out:
      - L914
      sources_out: []
      min_fault_a: 460.16027929137726
      sGroup: 2
    - lines_out:
      - L12
      sources_out:
      - S3
      min_fault_a: 459.99532687053335
      sGroup: 2
    - lines_out:
      - L79
      sources_out:
      - S2
      min_fault_a: 459.76790645877304
      sGroup: 2
    - lines_out:
      - L613
      sources_out: []
      min_fault_a: 457.67882873665957
      sGroup: 3
    - lines_out:
      - L49
      sources_out: []
      min_fault_a: 456.80667376341717
      sGroup: 3
    - lines_out:
      - L79
      sources_out:
      - S6
      min_fault_a: 454.8096619663603
      sGroup: 3
    - lines_out:
      - L910
      sources_out: []
      min_fault_a: 452.66185427030643
      sGroup: 3
    - lines_out:
      - L612
      sources_out: []
      min_fault_a: 450.33590975592335
      sGroup: 3
    - lines_out:
      - L1213
      sources_out: []
      min_fault_a: 448.98302536975666
      sGroup: 3
    - lines_out:
      - L25
      sources_out:
      - S6
      min_fault_a: 447.8544040816456
      sGroup: 3
    - lines_out: []
      sources_out: []
      min_fault_a: 446.8349635488765
      sGroup: 3
    - lines_out:
      - L23
      sources_out: []
      min_fault_a: 445.7645591165684
      sGroup: 3
    - lines_out:
      - L25
      sources_out: []
      min_fault_a: 440.8033956918147
      sGroup: 3
    - lines_out:
      - L12
      sources_out:
      - S2
      min_fault_a: 439.32587595744303
      sGroup: 3
    - lines_out:
      - L79
      sources_out: []
      min_fault_a: 436.27304741407534
      sGroup: 3
    - lines_out:
      - L12
      sources_out:
      - S6
      min_fault_a: 435.7633271572193
      sGroup: 3
    - lines_out:
      - L12
      sources_out:
      - S8
      min_fault_a: 433.1830830119703
      sGroup: 3
    - lines_out:
      - L12
      sources_out: []
      min_fault_a: 399.41676052413754
      sGroup: 4
    - lines_out:
      - L24
      sources_out:
      - S1
      min_fault_a: 347.5977330395682
      sGroup: 5
    - lines_out:
      - L34
      sources_out:
      - S1
      min_fault_a: 268.0269399145925
      sGroup: 6
    - lines_out:
      - L611
      sources_out:
      - S1
      min_fault_a: 267.4035576418367
      sGroup: 6
    - lines_out:
      - L15
      sources_out:
      - S8
      min_fault_a: 267.08544431971006
      sGroup: 6
    - lines_out:
      - L15
      sources_out:
      - S3
      min_fault_a: 263.5707685080963
      sGroup: 6
    - lines_out:
      - L1314
      sources_out:
      - S1
      min_fault_a: 259.5247948845011
      sGroup: 6
    - lines_out:
      - L15
      sources_out:
      - S2
      min_fault_a: 258.5024418565298
      sGroup: 6
    - lines_out:
      - L15
      sources_out: []
      min_fault_a: 258.1498765366115
      sGroup: 6
    - lines_out:
      - L1011
      sources_out:
      - S1
      min_fault_a: 255.19200519751635
      sGroup: 6
    - lines_out:
      - L47
      sources_out:
      - S1
      min_fault_a: 254.59127923294915
      sGroup: 6
    - lines_out:
      - L613
      sources_out:
      - S1
      min_fault_a: 245.926021507788
      sGroup: 6
    - lines_out:
      - L914
      sources_out:
      - S1
      min_fault_a: 244.29698365605464
      sGroup: 6
    - lines_out:
      - L49
      sources_out:
      - S1
      min_fault_a: 243.78313989190136
      sGroup: 6
    - lines_out:
      - L612
      sources_out:
      - S1
      min_fault_a: 238.5456144352897
      sGroup: 7
    - lines_out:
      - L910
      sources_out:
      - S1
      min_fault_a: 236.99696745460633
      sGroup: 7
    - lines_out:
      - L1213
      sources_out:
      - S1
      min_fault_a: 236.6067675208419
      sGroup: 7
    - lines_out: []
      sources_out:
      - S1
      min_fault_a: 234.6105832894197
      sGroup: 7
    - lines_out:
      - L12
      sources_out:
      - S1
      min_fault_a: 233.2599860066815
      sGroup: 7
    - lines_out:
      - L15
      sources_out:
      - S1
      min_fault_a: 233.24143763513754
      sGroup: 7
    - lines_out:
      - L78
      sources_out:
      - S1
      min_fault_a: 227.72853861226298
      sGroup: 7
    - lines_out:
      - L25
      sources_out:
      - S1
      min_fault_a: 225.57657863857318
      sGroup: 7
    - lines_out:
      - L23
      sources_out:
      - S1
      min_fault_a: 219.64095772494215
      sGroup: 7
    - lines_out:
      - L79
      sources_out:
      - S1
      min_fault_a: 219.6209983660962
      sGroup: 7
  R56:
    relay: R56
    width_a: 80.0
    groups:
    - sGroup: 1
      lower_a: 755.2756025599424
      upper_a: 835.2756025599424
      StrVal: 438.48886683762584
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 2
      lower_a: 675.2756025599424
      upper_a: 755.2756025599424
      StrVal: 438.48886683762584
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 3
      lower_a: 595.2756025599424
      upper_a: 675.2756025599424
      StrVal: 438.48886683762584
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 4
      lower_a: 515.2756025599424
      upper_a: 595.2756025599424
      StrVal: 438.48886683762584
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 5
      lower_a: 435.2756025599424
      upper_a: 515.2756025599424
      StrVal: 435.2756025599424
      TmMult: 0.025
      curve: standard inverse/IEC
    selection:
    - lines_out:
      - L79
      sources_out:
      - S6
      min_fault_a: 835.2756025599424
      sGroup: 1
    - lines_out:
      - L914
      sources_out:
      - S6
      min_fault_a: 808.1229691571009
      sGroup: 1
    - lines_out:
      - L1314
      sources_out:
      - S6
      min_fault_a: 799.7758327793573
      sGroup: 1
    - lines_out:
      - L47
      sources_out:
      - S6
      min_fault_a: 781.9297627372997
      sGroup: 1
    - lines_out:
      - L1011
      sources_out:
      - S6
      min_fault_a: 777.534268925565
      sGroup: 1
    - lines_out:
      - L910
      sources_out:
      - S6
      min_fault_a: 775.6438279427765
      sGroup: 1
    - lines_out:
      - L611
      sources_out:
      - S6
      min_fault_a: 769.7114320393705
      sGroup: 1
    - lines_out:
      - L49
      sources_out:
      - S6
      min_fault_a: 724.5205937797879
      sGroup: 2
    - lines_out:
      - L34
      sources_out:
      - S6
      min_fault_a: 723.2466745486746
      sGroup: 2
    - lines_out:
      - L24
      sources_out:
      - S6
      min_fault_a: 718.386373692402
      sGroup: 2
    - lines_out:
      - L45
      sources_out:
      - S6
      min_fault_a: 711.4969047327737
      sGroup: 2
    - lines_out:
      - L78
      sources_out:
      - S6
      min_fault_a: 707.3763028248505
      sGroup: 2
    - lines_out:
      - L613
      sources_out:
      - S6
      min_fault_a: 693.3629949793489
      sGroup: 2
    - lines_out:
      - L612
      sources_out:
      - S6
      min_fault_a: 678.8477857632772
      sGroup: 2
    - lines_out:
      - L1213
      sources_out:
      - S6
      min_fault_a: 677.9625748963973
      sGroup: 2
    - lines_out: []
      sources_out:
      - S6
      min_fault_a: 673.1661940531806
      sGroup: 3
    - lines_out:
      - L79
      sources_out: []
      min_fault_a: 663.5541048171934
      sGroup: 3
    - lines_out:
      - L23
      sources_out:
      - S6
      min_fault_a: 662.5433671451573
      sGroup: 3
    - lines_out:
      - L12
      sources_out:
      - S6
      min_fault_a: 653.0964991095137
      sGroup: 3
    - lines_out:
      - L47
      sources_out:
      - S8
      min_fault_a: 651.1706673938164
      sGroup: 3
    - lines_out:
      - L79
      sources_out:
      - S2
      min_fault_a: 650.6808692548146
      sGroup: 3
    - lines_out:
      - L79
      sources_out:
      - S8
      min_fault_a: 646.7829804355752
      sGroup: 3
    - lines_out:
      - L25
      sources_out:
      - S6
      min_fault_a: 642.3116738219968
      sGroup: 3
    - lines_out:
      - L79
      sources_out:
      - S3
      min_fault_a: 639.3048562202626
      sGroup: 3
    - lines_out:
      - L914
      sources_out: []
      min_fault_a: 634.0279120826699
      sGroup: 3
    - lines_out:
      - L914
      sources_out:
      - S8
      min_fault_a: 631.7662994147789
      sGroup: 3
    - lines_out:
      - L1314
      sources_out: []
      min_fault_a: 625.8455098438519
      sGroup: 3
    - lines_out:
      - L910
      sources_out:
      - S8
      min_fault_a: 622.0466632134635
      sGroup: 3
    - lines_out:
      - L1314
      sources_out:
      - S8
      min_fault_a: 619.7777383533659
      sGroup: 3
    - lines_out:
      - L1011
      sources_out:
      - S8
      min_fault_a: 614.1065384818586
      sGroup: 3
    - lines_out:
      - L47
      sources_out: []
      min_fault_a: 612.7788681039847
      sGroup: 3
    - lines_out:
      - L1011
      sources_out: []
      min_fault_a: 607.3743285932927
      sGroup: 3
    - lines_out:
      - L910
      sources_out: []
      min_fault_a: 603.1631890986512
      sGroup: 3
    - lines_out:
      - L914
      sources_out:
      - S2
      min_fault_a: 601.0260882113361
      sGroup: 3
    - lines_out:
      - L611
      sources_out: []
      min_fault_a: 599.7122128040675
      sGroup: 3
    - lines_out:
      - L49
      sources_out:
      - S8
      min_fault_a: 599.6787039380436
      sGroup: 3
    - lines_out:
      - L1314
      sources_out:
      - S2
      min_fault_a: 598.9275079666966
      sGroup: 3
    - lines_out:
      - L47
      sources_out:
      - S3
      min_fault_a: 597.7915703105483
      sGroup: 3
    - lines_out:
      - L611
      sources_out:
      - S8
      min_fault_a: 597.632950023837
      sGroup: 3
    - lines_out:
      - L34
      sources_out:
      - S8
      min_fault_a: 596.5865109212444
      sGroup: 3
    - lines_out:
      - L47
      sources_out:
      - S2
      min_fault_a: 592.128261333775
      sGroup: 4
    - lines_out:
      - L24
      sources_out:
      - S8
      min_fault_a: 589.7575645146626
      sGroup: 4
    - lines_out:
      - L1314
      sources_out:
      - S3
      min_fault_a: 586.943259737559
      sGroup: 4
    - lines_out:
      - L910
      sources_out:
      - S2
      min_fault_a: 585.7359244662621
      sGroup: 4
    - lines_out:
      - L914
      sources_out:
      - S3
      min_fault_a: 585.1886500105442
      sGroup: 4
    - lines_out:
      - L45
      sources_out:
      - S8
      min_fault_a: 583.8875313840601
      sGroup: 4
    - lines_out:
      - L1011
      sources_out:
      - S2
      min_fault_a: 577.4979846364618
      sGroup: 4
    - lines_out:
      - L611
      sources_out:
      - S2
      min_fault_a: 574.8885064649039
      sGroup: 4
    - lines_out:
      - L613
      sources_out:
      - S8
      min_fault_a: 571.1591101462938
      sGroup: 4
    - lines_out:
      - L45
      sources_out:
      - S2
      min_fault_a: 569.2603926800385
      sGroup: 4
    - lines_out:
      - L78
      sources_out:
      - S2
      min_fault_a: 569.1755274935655
      sGroup: 4
    - lines_out:
      - L34
      sources_out: []
      min_fault_a: 568.095958697938
      sGroup: 4
    - lines_out:
      - L49
      sources_out:
      - S2
      min_fault_a: 565.9698081790538
      sGroup: 4
    - lines_out:
      - L611
      sources_out:
      - S3
      min_fault_a: 564.1144805638867
      sGroup: 4
    - lines_out:
      - L910
      sources_out:
      - S3
      min_fault_a: 561.9586292281658
      sGroup: 4
    - lines_out:
      - L34
      sources_out:
      - S2
      min_fault_a: 561.7396136938521
      sGroup: 4
    - lines_out:
      - L49
      sources_out: []
      min_fault_a: 560.3636156445157
      sGroup: 4
    - lines_out:
      - L1011
      sources_out:
      - S3
      min_fault_a: 560.3480426728541
      sGroup: 4
    - lines_out:
      - L1213
      sources_out:
      - S8
      min_fault_a: 559.9380850912322
      sGroup: 4
    - lines_out:
      - L24
      sources_out: []
      min_fault_a: 559.636496911059
      sGroup: 4
    - lines_out:
      - L612
      sources_out:
      - S8
      min_fault_a: 559.0854796614229
      sGroup: 4
    - lines_out:
      - L45
      sources_out:
      - S3
      min_fault_a: 554.7045610622098
      sGroup: 4
    - lines_out: []
      sources_out:
      - S8
      min_fault_a: 554.0043645963766
      sGroup: 4
    - lines_out:
      - L78
      sources_out: []
      min_fault_a: 554.0043500980844
      sGroup: 4
    - lines_out:
      - L78
      sources_out:
      - S8
      min_fault_a: 554.0043500980831
      sGroup: 4
    - lines_out:
      - L24
      sources_out:
      - S2
      min_fault_a: 550.030975779178
      sGroup: 4
    - lines_out:
      - L45
      sources_out: []
      min_fault_a: 548.845808289244
      sGroup: 4
    - lines_out:
      - L24
      sources_out:
      - S3
      min_fault_a: 547.7317294868593
      sGroup: 4
    - lines_out:
      - L23
      sources_out:
      - S2
      min_fault_a: 543.7236771181574
      sGroup: 4
    - lines_out:
      - L613
      sources_out:
      - S2
      min_fault_a: 542.3501141917793
      sGroup: 4
    - lines_out:
      - L23
      sources_out:
      - S8
      min_fault_a: 542.2972451680228
      sGroup: 4
    - lines_out:
      - L1213
      sources_out:
      - S2
      min_fault_a: 539.627435505078
      sGroup: 4
    - lines_out:
      - L612
      sources_out:
      - S2
      min_fault_a: 538.1738018576834
      sGroup: 4
    - lines_out: []
      sources_out:
      - S2
      min_fault_a: 537.6914187441512
      sGroup: 4
    - lines_out:
      - L78
      sources_out:
      - S3
      min_fault_a: 537.0720967515441
      sGroup: 4
    - lines_out:
      - L613
      sources_out: []
      min_fault_a: 536.1629994360579
      sGroup: 4
    - lines_out:
      - L49
      sources_out:
      - S3
      min_fault_a: 535.9345335999906
      sGroup: 4
    - lines_out:
      - L25
      sources_out:
      - S8
      min_fault_a: 531.9825012772939
      sGroup: 4
    - lines_out:
      - L612
      sources_out: []
      min_fault_a: 527.410710702181
      sGroup: 4
    - lines_out:
      - L1213
      sources_out: []
      min_fault_a: 526.3404324183851
      sGroup: 4
    - lines_out:
      - L12
      sources_out:
      - S8
      min_fault_a: 526.2920216169332
      sGroup: 4
    - lines_out: []
      sources_out: []
      min_fault_a: 523.5239829903006
      sGroup: 4
    - lines_out:
      - L23
      sources_out:
      - S3
      min_fault_a: 523.0765903298976
      sGroup: 4
    - lines_out:
      - L613
      sources_out:
      - S3
      min_fault_a: 516.5791138451842
      sGroup: 4
    - lines_out:
      - L34
      sources_out:
      - S3
      min_fault_a: 514.3904086143162
      sGroup: 5
    - lines_out:
      - L1213
      sources_out:
      - S3
      min_fault_a: 512.9324847179107
      sGroup: 5
    - lines_out:
      - L612
      sources_out:
      - S3
      min_fault_a: 512.7484478156803
      sGroup: 5
    - lines_out: []
      sources_out:
      - S3
      min_fault_a: 512.4003971872128
      sGroup: 5
    - lines_out:
      - L23
      sources_out: []
      min_fault_a: 509.7552534452647
      sGroup: 5
    - lines_out:
      - L25
      sources_out:
      - S2
      min_fault_a: 501.1359791492468
      sGroup: 5
    - lines_out:
      - L12
      sources_out: []
      min_fault_a: 500.4152349290219
      sGroup: 5
    - lines_out:
      - L12
      sources_out:
      - S2
      min_fault_a: 499.718060629258
      sGroup: 5
    - lines_out:
      - L25
      sources_out:
      - S3
      min_fault_a: 499.16509704608285
      sGroup: 5
    - lines_out:
      - L25
      sources_out: []
      min_fault_a: 497.72363267131067
      sGroup: 5
    - lines_out:
      - L12
      sources_out:
      - S3
      min_fault_a: 494.08962815699226
      sGroup: 5
    - lines_out:
      - L15
      sources_out:
      - S6
      min_fault_a: 472.6416405080614
      sGroup: 5
  R611:
    relay: R611
    width_a: 100.0
    groups:
    - sGroup: 1
      lower_a: 903.448795991789
      upper_a: 1003.448795991789
      StrVal: 451.7243979958945
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 2
      lower_a: 803.448795991789
      upper_a: 903.448795991789
      StrVal: 401.7243979958945
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 3
      lower_a: 703.448795991789
      upper_a: 803.448795991789
      StrVal: 355.5926351555362
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 4
      lower_a: 603.448795991789
      upper_a: 703.448795991789
      StrVal: 355.5926351555362
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 5
      lower_a: 503.448795991789
      upper_a: 603.448795991789
      StrVal: 355.5926351555362
      TmMult: 0.025
      curve: standard inverse/IEC
    selection:
    - lines_out:
      - L910
      sources_out:
      - S6
      min_fault_a: 1003.448795991789
      sGroup: 1
    - lines_out:
      - L1011
      sources_out:
      - S6
      min_fault_a: 943.2242253973668
      sGroup: 1
    - lines_out:
      - L910
      sources_out: []
      min_fault_a: 827.0830336507797
      sGroup: 2
    - lines_out:
      - L910
      sources_out:
      - S2
      min_fault_a: 794.2077267714784
      sGroup: 3
    - lines_out:
      - L910
      sources_out:
      - S3
      min_fault_a: 782.608770169426
      sGroup: 3
    - lines_out:
      - L910
      sources_out:
      - S8
      min_fault_a: 779.73784387857
      sGroup: 3
    - lines_out:
      - L1011
      sources_out: []
      min_fault_a: 775.8192804950154
      sGroup: 3
    - lines_out:
      - L1011
      sources_out:
      - S2
      min_fault_a: 752.6605954059013
      sGroup: 3
    - lines_out:
      - L910
      sources_out:
      - S1
      min_fault_a: 742.0864209336759
      sGroup: 3
    - lines_out:
      - L1011
      sources_out:
      - S3
      min_fault_a: 740.004656844543
      sGroup: 3
    - lines_out:
      - L1011
      sources_out:
      - S8
      min_fault_a: 735.5159414285737
      sGroup: 3
    - lines_out:
      - L79
      sources_out:
      - S6
      min_fault_a: 721.9142251117679
      sGroup: 3
    - lines_out:
      - L1011
      sources_out:
      - S1
      min_fault_a: 702.097660009437
      sGroup: 4
    - lines_out:
      - L47
      sources_out:
      - S6
      min_fault_a: 697.0287283686711
      sGroup: 4
    - lines_out:
      - L78
      sources_out:
      - S6
      min_fault_a: 681.0194343024295
      sGroup: 4
    - lines_out:
      - L45
      sources_out:
      - S6
      min_fault_a: 661.9763917340165
      sGroup: 4
    - lines_out:
      - L24
      sources_out:
      - S6
      min_fault_a: 643.8037483417568
      sGroup: 4
    - lines_out:
      - L49
      sources_out:
      - S6
      min_fault_a: 641.6255197586614
      sGroup: 4
    - lines_out: []
      sources_out:
      - S6
      min_fault_a: 634.6157140778968
      sGroup: 4
    - lines_out:
      - L34
      sources_out:
      - S6
      min_fault_a: 634.0107619416167
      sGroup: 4
    - lines_out:
      - L612
      sources_out:
      - S6
      min_fault_a: 631.908215993767
      sGroup: 4
    - lines_out:
      - L1213
      sources_out:
      - S6
      min_fault_a: 631.0993855885212
      sGroup: 4
    - lines_out:
      - L23
      sources_out:
      - S6
      min_fault_a: 630.8061202552261
      sGroup: 4
    - lines_out:
      - L1314
      sources_out:
      - S1
      min_fault_a: 626.0432011127308
      sGroup: 4
    - lines_out:
      - L1314
      sources_out:
      - S8
      min_fault_a: 625.4836571949869
      sGroup: 4
    - lines_out:
      - L613
      sources_out:
      - S6
      min_fault_a: 621.5490335868432
      sGroup: 4
    - lines_out:
      - L1314
      sources_out:
      - S3
      min_fault_a: 620.7525979935162
      sGroup: 4
    - lines_out:
      - L25
      sources_out:
      - S6
      min_fault_a: 616.8866747912191
      sGroup: 4
    - lines_out:
      - L79
      sources_out:
      - S1
      min_fault_a: 614.2823409404637
      sGroup: 4
    - lines_out:
      - L1314
      sources_out: []
      min_fault_a: 613.713408867684
      sGroup: 4
    - lines_out:
      - L1314
      sources_out:
      - S2
      min_fault_a: 609.8530539388323
      sGroup: 4
    - lines_out:
      - L12
      sources_out:
      - S6
      min_fault_a: 607.8056123215954
      sGroup: 4
    - lines_out:
      - L49
      sources_out:
      - S1
      min_fault_a: 604.4108086724627
      sGroup: 4
    - lines_out:
      - L34
      sources_out:
      - S1
      min_fault_a: 603.4843905538954
      sGroup: 4
    - lines_out:
      - L24
      sources_out:
      - S1
      min_fault_a: 603.379494637561
      sGroup: 5
    - lines_out:
      - L1213
      sources_out:
      - S1
      min_fault_a: 600.8529696290944
      sGroup: 5
    - lines_out:
      - L613
      sources_out:
      - S1
      min_fault_a: 600.2614557292375
      sGroup: 5
    - lines_out: []
      sources_out:
      - S1
      min_fault_a: 598.9837262688684
      sGroup: 5
    - lines_out:
      - L47
      sources_out:
      - S1
      min_fault_a: 598.9692546268755
      sGroup: 5
    - lines_out:
      - L45
      sources_out:
      - S1
      min_fault_a: 597.6948810889908
      sGroup: 5
    - lines_out:
      - L12
      sources_out:
      - S1
      min_fault_a: 596.7223366593985
      sGroup: 5
    - lines_out:
      - L15
      sources_out:
      - S1
      min_fault_a: 596.7197238162336
      sGroup: 5
    - lines_out:
      - L47
      sources_out:
      - S8
      min_fault_a: 595.7756874995267
      sGroup: 5
    - lines_out:
      - L79
      sources_out:
      - S8
      min_fault_a: 595.5871977307975
      sGroup: 5
    - lines_out:
      - L23
      sources_out:
      - S1
      min_fault_a: 595.2588094717286
      sGroup: 5
    - lines_out:
      - L79
      sources_out:
      - S3
      min_fault_a: 594.8240048197092
      sGroup: 5
    - lines_out:
      - L49
      sources_out:
      - S8
      min_fault_a: 593.0766825656239
      sGroup: 5
    - lines_out:
      - L34
      sources_out:
      - S8
      min_fault_a: 593.0190983519307
      sGroup: 5
    - lines_out:
      - L79
      sources_out: []
      min_fault_a: 592.9939032834905
      sGroup: 5
    - lines_out:
      - L25
      sources_out:
      - S1
      min_fault_a: 592.7126708351963
      sGroup: 5
    - lines_out:
      - L24
      sources_out:
      - S8
      min_fault_a: 592.5847615616592
      sGroup: 5
    - lines_out:
      - L613
      sources_out:
      - S8
      min_fault_a: 591.7992892554503
      sGroup: 5
    - lines_out:
      - L79
      sources_out:
      - S2
      min_fault_a: 591.5041372397206
      sGroup: 5
    - lines_out:
      - L78
      sources_out:
      - S3
      min_fault_a: 591.4965462869417
      sGroup: 5
    - lines_out:
      - L49
      sources_out: []
      min_fault_a: 590.6518274612688
      sGroup: 5
    - lines_out:
      - L45
      sources_out:
      - S8
      min_fault_a: 590.4617992802135
      sGroup: 5
    - lines_out:
      - L45
      sources_out:
      - S3
      min_fault_a: 589.9630341990619
      sGroup: 5
    - lines_out:
      - L1213
      sources_out:
      - S8
      min_fault_a: 589.8575866325502
      sGroup: 5
    - lines_out:
      - L612
      sources_out:
      - S1
      min_fault_a: 589.8096015173372
      sGroup: 5
    - lines_out:
      - L24
      sources_out: []
      min_fault_a: 589.075226597557
      sGroup: 5
    - lines_out:
      - L1213
      sources_out: []
      min_fault_a: 587.9721732735692
      sGroup: 5
    - lines_out:
      - L24
      sources_out:
      - S3
      min_fault_a: 587.6989914484927
      sGroup: 5
    - lines_out:
      - L613
      sources_out:
      - S3
      min_fault_a: 587.5905290034655
      sGroup: 5
    - lines_out: []
      sources_out:
      - S8
      min_fault_a: 587.2173105690576
      sGroup: 5
    - lines_out:
      - L78
      sources_out: []
      min_fault_a: 587.2173072619777
      sGroup: 5
    - lines_out:
      - L78
      sources_out:
      - S8
      min_fault_a: 587.2173072619748
      sGroup: 5
    - lines_out:
      - L12
      sources_out:
      - S8
      min_fault_a: 587.1995759900491
      sGroup: 5
    - lines_out:
      - L23
      sources_out:
      - S3
      min_fault_a: 586.9568113045513
      sGroup: 5
    - lines_out:
      - L78
      sources_out:
      - S2
      min_fault_a: 586.7122884351284
      sGroup: 5
    - lines_out:
      - L12
      sources_out: []
      min_fault_a: 586.4141632237113
      sGroup: 5
    - lines_out: []
      sources_out: []
      min_fault_a: 586.0620443102134
      sGroup: 5
    - lines_out:
      - L49
      sources_out:
      - S3
      min_fault_a: 586.0130824211092
      sGroup: 5
    - lines_out:
      - L56
      sources_out:
      - S1
      min_fault_a: 585.992916187875
      sGroup: 5
    - lines_out:
      - L1213
      sources_out:
      - S3
      min_fault_a: 585.6441308214851
      sGroup: 5
    - lines_out:
      - L47
      sources_out: []
      min_fault_a: 585.3721356292149
      sGroup: 5
    - lines_out:
      - L23
      sources_out:
      - S8
      min_fault_a: 585.3590364726882
      sGroup: 5
    - lines_out:
      - L15
      sources_out: []
      min_fault_a: 584.4334979738367
      sGroup: 5
    - lines_out:
      - L45
      sources_out: []
      min_fault_a: 583.8850558562356
      sGroup: 5
    - lines_out:
      - L34
      sources_out: []
      min_fault_a: 583.8033779851452
      sGroup: 5
    - lines_out:
      - L23
      sources_out: []
      min_fault_a: 583.5210908825317
      sGroup: 5
    - lines_out: []
      sources_out:
      - S3
      min_fault_a: 583.0412137371161
      sGroup: 5
    - lines_out:
      - L34
      sources_out:
      - S2
      min_fault_a: 582.7379266834014
      sGroup: 5
    - lines_out:
      - L12
      sources_out:
      - S3
      min_fault_a: 582.5191675635474
      sGroup: 5
    - lines_out:
      - L34
      sources_out:
      - S3
      min_fault_a: 582.4283253493084
      sGroup: 5
    - lines_out:
      - L49
      sources_out:
      - S2
      min_fault_a: 582.304499673072
      sGroup: 5
    - lines_out:
      - L914
      sources_out:
      - S8
      min_fault_a: 582.0125124906289
      sGroup: 5
    - lines_out:
      - L914
      sources_out:
      - S1
      min_fault_a: 581.9447307127709
      sGroup: 5
    - lines_out:
      - L613
      sources_out:
      - S2
      min_fault_a: 581.3636755599454
      sGroup: 5
    - lines_out:
      - L613
      sources_out: []
      min_fault_a: 580.9064175229647
      sGroup: 5
    - lines_out:
      - L25
      sources_out:
      - S8
      min_fault_a: 580.6964934890198
      sGroup: 5
    - lines_out:
      - L1213
      sources_out:
      - S2
      min_fault_a: 580.5339493266408
      sGroup: 5
    - lines_out:
      - L47
      sources_out:
      - S3
      min_fault_a: 579.8526142556093
      sGroup: 5
    - lines_out:
      - L25
      sources_out:
      - S3
      min_fault_a: 579.8180299376702
      sGroup: 5
    - lines_out:
      - L25
      sources_out: []
      min_fault_a: 579.7882304624695
      sGroup: 5
    - lines_out:
      - L24
      sources_out:
      - S2
      min_fault_a: 579.777635831513
      sGroup: 5
    - lines_out:
      - L612
      sources_out:
      - S8
      min_fault_a: 579.6868242799734
      sGroup: 5
    - lines_out:
      - L45
      sources_out:
      - S2
      min_fault_a: 579.404104107868
      sGroup: 5
    - lines_out:
      - L56
      sources_out: []
      min_fault_a: 579.0783136417687
      sGroup: 5
    - lines_out: []
      sources_out:
      - S2
      min_fault_a: 578.3581480300458
      sGroup: 5
    - lines_out:
      - L15
      sources_out:
      - S8
      min_fault_a: 578.0435137709218
      sGroup: 5
    - lines_out:
      - L12
      sources_out:
      - S2
      min_fault_a: 577.9201492275328
      sGroup: 5
    - lines_out:
      - L914
      sources_out:
      - S3
      min_fault_a: 577.5231726191612
      sGroup: 5
    - lines_out:
      - L25
      sources_out:
      - S2
      min_fault_a: 576.6812206168619
      sGroup: 5
    - lines_out:
      - L47
      sources_out:
      - S2
      min_fault_a: 576.6216045654701
      sGroup: 5
    - lines_out:
      - L612
      sources_out:
      - S3
      min_fault_a: 575.5999536946853
      sGroup: 5
    - lines_out:
      - L56
      sources_out:
      - S2
      min_fault_a: 575.3926642308849
      sGroup: 5
    - lines_out:
      - L23
      sources_out:
      - S2
      min_fault_a: 575.1440999634939
      sGroup: 5
    - lines_out:
      - L56
      sources_out:
      - S8
      min_fault_a: 574.0634479715143
      sGroup: 5
    - lines_out:
      - L1314
      sources_out:
      - S6
      min_fault_a: 573.8610929444385
      sGroup: 5
    - lines_out:
      - L612
      sources_out: []
      min_fault_a: 570.4355913750169
      sGroup: 5
    - lines_out:
      - L612
      sources_out:
      - S2
      min_fault_a: 570.3311496802143
      sGroup: 5
    - lines_out:
      - L914
      sources_out: []
      min_fault_a: 570.133053668434
      sGroup: 5
    - lines_out:
      - L914
      sources_out:
      - S6
      min_fault_a: 569.6204173353552
      sGroup: 5
    - lines_out:
      - L15
      sources_out:
      - S2
      min_fault_a: 567.1519722387612
      sGroup: 5
    - lines_out:
      - L15
      sources_out:
      - S3
      min_fault_a: 566.9514656096177
      sGroup: 5
    - lines_out:
      - L914
      sources_out:
      - S2
      min_fault_a: 566.3793872333117
      sGroup: 5
    - lines_out:
      - L56
      sources_out:
      - S3
      min_fault_a: 565.6425814125782
      sGroup: 5
    - lines_out:
      - L78
      sources_out:
      - S1
      min_fault_a: 556.074285530211
      sGroup: 5
    - lines_out:
      - L15
      sources_out:
      - S6
      min_fault_a: 510.06862023203126
      sGroup: 5
  R612:
    relay: R612
    width_a: 100.0
    groups:
    - sGroup: 1
      lower_a: 910.2842326053793
      upper_a: 1010.2842326053793
      StrVal: 455.14211630268966
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 2
      lower_a: 710.2842326053793
      upper_a: 810.2842326053793
      StrVal: 355.14211630268966
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 3
      lower_a: 610.2842326053793
      upper_a: 710.2842326053793
      StrVal: 334.2305163056065
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 4
      lower_a: 510.2842326053793
      upper_a: 610.2842326053793
      StrVal: 334.2305163056065
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 5
      lower_a: 410.2842326053793
      upper_a: 510.2842326053793
      StrVal: 334.2305163056065
      TmMult: 0.025
      curve: standard inverse/IEC
    selection:
    - lines_out:
      - L1213
      sources_out:
      - S6
      min_fault_a: 1010.2842326053793
      sGroup: 1
    - lines_out:
      - L1213
      sources_out: []
      min_fault_a: 797.289275737811
      sGroup: 2
    - lines_out:
      - L1213
      sources_out:
      - S8
      min_fault_a: 782.8146782096071
      sGroup: 2
    - lines_out:
      - L1213
      sources_out:
      - S2
      min_fault_a: 769.7031105269856
      sGroup: 2
    - lines_out:
      - L1213
      sources_out:
      - S3
      min_fault_a: 758.4758008040902
      sGroup: 2
    - lines_out:
      - L1213
      sources_out:
      - S1
      min_fault_a: 740.418770560832
      sGroup: 2
    - lines_out:
      - L914
      sources_out:
      - S6
      min_fault_a: 722.2085059702051
      sGroup: 2
    - lines_out:
      - L613
      sources_out:
      - S6
      min_fault_a: 700.2977572893518
      sGroup: 3
    - lines_out:
      - L1314
      sources_out:
      - S6
      min_fault_a: 694.7696822499387
      sGroup: 3
    - lines_out:
      - L79
      sources_out:
      - S6
      min_fault_a: 660.5354271390664
      sGroup: 3
    - lines_out:
      - L78
      sources_out:
      - S6
      min_fault_a: 649.0796669930198
      sGroup: 3
    - lines_out:
      - L47
      sources_out:
      - S6
      min_fault_a: 642.9303621484968
      sGroup: 3
    - lines_out:
      - L45
      sources_out:
      - S6
      min_fault_a: 635.7341754360307
      sGroup: 3
    - lines_out:
      - L23
      sources_out:
      - S6
      min_fault_a: 616.9980099660531
      sGroup: 3
    - lines_out:
      - L910
      sources_out:
      - S6
      min_fault_a: 615.4805448715945
      sGroup: 3
    - lines_out: []
      sources_out:
      - S6
      min_fault_a: 614.5357887331687
      sGroup: 3
    - lines_out:
      - L613
      sources_out:
      - S1
      min_fault_a: 609.152855983593
      sGroup: 4
    - lines_out:
      - L1011
      sources_out:
      - S6
      min_fault_a: 606.0437711178158
      sGroup: 4
    - lines_out:
      - L24
      sources_out:
      - S6
      min_fault_a: 604.4299124486824
      sGroup: 4
    - lines_out:
      - L49
      sources_out:
      - S6
      min_fault_a: 600.3949039432862
      sGroup: 4
    - lines_out:
      - L914
      sources_out: []
      min_fault_a: 599.402187081267
      sGroup: 4
    - lines_out:
      - L613
      sources_out:
      - S8
      min_fault_a: 595.5105467116921
      sGroup: 4
    - lines_out:
      - L611
      sources_out:
      - S6
      min_fault_a: 593.9089699045627
      sGroup: 4
    - lines_out:
      - L25
      sources_out:
      - S6
      min_fault_a: 593.1050591697297
      sGroup: 4
    - lines_out:
      - L613
      sources_out:
      - S3
      min_fault_a: 591.4108602403635
      sGroup: 4
    - lines_out:
      - L34
      sources_out:
      - S6
      min_fault_a: 590.6737729551356
      sGroup: 4
    - lines_out:
      - L613
      sources_out: []
      min_fault_a: 589.0889386278052
      sGroup: 4
    - lines_out:
      - L12
      sources_out:
      - S6
      min_fault_a: 587.8708654304944
      sGroup: 4
    - lines_out:
      - L613
      sources_out:
      - S2
      min_fault_a: 587.8126365996277
      sGroup: 4
    - lines_out:
      - L914
      sources_out:
      - S2
      min_fault_a: 577.0909749893926
      sGroup: 4
    - lines_out:
      - L1314
      sources_out: []
      min_fault_a: 570.7721569580336
      sGroup: 4
    - lines_out:
      - L914
      sources_out:
      - S3
      min_fault_a: 562.8134536467979
      sGroup: 4
    - lines_out:
      - L914
      sources_out:
      - S8
      min_fault_a: 558.2003603648528
      sGroup: 4
    - lines_out:
      - L1314
      sources_out:
      - S2
      min_fault_a: 551.9821759210213
      sGroup: 4
    - lines_out:
      - L47
      sources_out: []
      min_fault_a: 551.4499291039391
      sGroup: 4
    - lines_out:
      - L1314
      sources_out:
      - S3
      min_fault_a: 542.7782539044135
      sGroup: 4
    - lines_out:
      - L47
      sources_out:
      - S8
      min_fault_a: 540.30935899927
      sGroup: 4
    - lines_out:
      - L45
      sources_out: []
      min_fault_a: 536.4194086456368
      sGroup: 4
    - lines_out:
      - L47
      sources_out:
      - S2
      min_fault_a: 534.8528552648055
      sGroup: 4
    - lines_out:
      - L1314
      sources_out:
      - S8
      min_fault_a: 534.6831108521243
      sGroup: 4
    - lines_out:
      - L45
      sources_out:
      - S8
      min_fault_a: 534.4870417175999
      sGroup: 4
    - lines_out:
      - L79
      sources_out: []
      min_fault_a: 528.2448148255361
      sGroup: 4
    - lines_out:
      - L47
      sources_out:
      - S3
      min_fault_a: 522.5152442270244
      sGroup: 4
    - lines_out: []
      sources_out:
      - S8
      min_fault_a: 519.5234381491936
      sGroup: 4
    - lines_out:
      - L78
      sources_out:
      - S8
      min_fault_a: 519.5234195141439
      sGroup: 4
    - lines_out:
      - L78
      sources_out: []
      min_fault_a: 519.5234195141417
      sGroup: 4
    - lines_out:
      - L914
      sources_out:
      - S1
      min_fault_a: 516.1175807899721
      sGroup: 4
    - lines_out: []
      sources_out: []
      min_fault_a: 515.7139480751583
      sGroup: 4
    - lines_out:
      - L45
      sources_out:
      - S2
      min_fault_a: 515.0998820592661
      sGroup: 4
    - lines_out:
      - L23
      sources_out:
      - S8
      min_fault_a: 513.6658798853254
      sGroup: 4
    - lines_out:
      - L79
      sources_out:
      - S8
      min_fault_a: 511.7261560909936
      sGroup: 4
    - lines_out:
      - L24
      sources_out: []
      min_fault_a: 511.71039254082183
      sGroup: 4
    - lines_out:
      - L79
      sources_out:
      - S2
      min_fault_a: 510.8161280184192
      sGroup: 4
    - lines_out:
      - L23
      sources_out: []
      min_fault_a: 510.4535661444193
      sGroup: 4
    - lines_out:
      - L15
      sources_out:
      - S6
      min_fault_a: 509.72873616854235
      sGroup: 5
    - lines_out:
      - L45
      sources_out:
      - S3
      min_fault_a: 505.9873165614215
      sGroup: 5
    - lines_out:
      - L12
      sources_out: []
      min_fault_a: 503.46314598035815
      sGroup: 5
    - lines_out:
      - L24
      sources_out:
      - S8
      min_fault_a: 501.8193626357265
      sGroup: 5
    - lines_out:
      - L79
      sources_out:
      - S3
      min_fault_a: 501.48149960362224
      sGroup: 5
    - lines_out:
      - L49
      sources_out: []
      min_fault_a: 499.29421933390745
      sGroup: 5
    - lines_out:
      - L12
      sources_out:
      - S8
      min_fault_a: 498.48269276361214
      sGroup: 5
    - lines_out:
      - L611
      sources_out:
      - S1
      min_fault_a: 497.6743022719133
      sGroup: 5
    - lines_out: []
      sources_out:
      - S2
      min_fault_a: 496.4910767414065
      sGroup: 5
    - lines_out:
      - L78
      sources_out:
      - S2
      min_fault_a: 495.51987928927895
      sGroup: 5
    - lines_out:
      - L1314
      sources_out:
      - S1
      min_fault_a: 495.50656734686146
      sGroup: 5
    - lines_out:
      - L34
      sources_out: []
      min_fault_a: 495.27028839945916
      sGroup: 5
    - lines_out:
      - L49
      sources_out:
      - S8
      min_fault_a: 494.6319712429467
      sGroup: 5
    - lines_out:
      - L24
      sources_out:
      - S2
      min_fault_a: 494.42645357083313
      sGroup: 5
    - lines_out:
      - L910
      sources_out: []
      min_fault_a: 493.993919316357
      sGroup: 5
    - lines_out:
      - L23
      sources_out:
      - S2
      min_fault_a: 493.8083066945648
      sGroup: 5
    - lines_out:
      - L1011
      sources_out:
      - S1
      min_fault_a: 492.750748442928
      sGroup: 5
    - lines_out:
      - L611
      sources_out:
      - S8
      min_fault_a: 490.7151064384442
      sGroup: 5
    - lines_out:
      - L79
      sources_out:
      - S1
      min_fault_a: 489.2012061236757
      sGroup: 5
    - lines_out:
      - L611
      sources_out:
      - S3
      min_fault_a: 487.4782192679972
      sGroup: 5
    - lines_out:
      - L24
      sources_out:
      - S3
      min_fault_a: 486.89221569253453
      sGroup: 5
    - lines_out:
      - L611
      sources_out: []
      min_fault_a: 486.8385426233751
      sGroup: 5
    - lines_out:
      - L49
      sources_out:
      - S1
      min_fault_a: 486.05732430941305
      sGroup: 5
    - lines_out:
      - L24
      sources_out:
      - S1
      min_fault_a: 485.72229330662003
      sGroup: 5
    - lines_out:
      - L23
      sources_out:
      - S3
      min_fault_a: 485.6897742810728
      sGroup: 5
    - lines_out:
      - L611
      sources_out:
      - S2
      min_fault_a: 485.35547101306173
      sGroup: 5
    - lines_out:
      - L34
      sources_out:
      - S1
      min_fault_a: 484.8874227615218
      sGroup: 5
    - lines_out:
      - L34
      sources_out:
      - S8
      min_fault_a: 484.2549357830324
      sGroup: 5
    - lines_out: []
      sources_out:
      - S1
      min_fault_a: 484.25309481749855
      sGroup: 5
    - lines_out:
      - L47
      sources_out:
      - S1
      min_fault_a: 484.2498409256015
      sGroup: 5
    - lines_out:
      - L25
      sources_out:
      - S8
      min_fault_a: 484.07201975391746
      sGroup: 5
    - lines_out:
      - L45
      sources_out:
      - S1
      min_fault_a: 483.73239518690787
      sGroup: 5
    - lines_out:
      - L1011
      sources_out: []
      min_fault_a: 483.467321041514
      sGroup: 5
    - lines_out:
      - L12
      sources_out:
      - S1
      min_fault_a: 483.27003551045414
      sGroup: 5
    - lines_out:
      - L15
      sources_out:
      - S1
      min_fault_a: 483.26889553389225
      sGroup: 5
    - lines_out:
      - L23
      sources_out:
      - S1
      min_fault_a: 482.5793619921304
      sGroup: 5
    - lines_out: []
      sources_out:
      - S3
      min_fault_a: 482.027054209522
      sGroup: 5
    - lines_out:
      - L25
      sources_out: []
      min_fault_a: 481.73513920844056
      sGroup: 5
    - lines_out:
      - L49
      sources_out:
      - S2
      min_fault_a: 481.57657300917293
      sGroup: 5
    - lines_out:
      - L25
      sources_out:
      - S1
      min_fault_a: 481.52087081772606
      sGroup: 5
    - lines_out:
      - L1011
      sources_out:
      - S8
      min_fault_a: 480.0547958188591
      sGroup: 5
    - lines_out:
      - L910
      sources_out:
      - S8
      min_fault_a: 478.52416893128805
      sGroup: 5
    - lines_out:
      - L34
      sources_out:
      - S2
      min_fault_a: 478.473474160657
      sGroup: 5
    - lines_out:
      - L34
      sources_out:
      - S3
      min_fault_a: 477.30881568438014
      sGroup: 5
    - lines_out:
      - L1011
      sources_out:
      - S3
      min_fault_a: 476.83451974047966
      sGroup: 5
    - lines_out:
      - L1011
      sources_out:
      - S2
      min_fault_a: 474.6980379048259
      sGroup: 5
    - lines_out:
      - L56
      sources_out:
      - S1
      min_fault_a: 474.3940925012558
      sGroup: 5
    - lines_out:
      - L12
      sources_out:
      - S2
      min_fault_a: 474.08592008390576
      sGroup: 5
    - lines_out:
      - L910
      sources_out:
      - S1
      min_fault_a: 473.3718298813252
      sGroup: 5
    - lines_out:
      - L78
      sources_out:
      - S3
      min_fault_a: 472.8657796497324
      sGroup: 5
    - lines_out:
      - L49
      sources_out:
      - S3
      min_fault_a: 472.22163517091985
      sGroup: 5
    - lines_out:
      - L25
      sources_out:
      - S2
      min_fault_a: 470.64007589833216
      sGroup: 5
    - lines_out:
      - L910
      sources_out:
      - S2
      min_fault_a: 468.12301580745054
      sGroup: 5
    - lines_out:
      - L56
      sources_out: []
      min_fault_a: 466.5816129824467
      sGroup: 5
    - lines_out:
      - L15
      sources_out: []
      min_fault_a: 466.3793231246032
      sGroup: 5
    - lines_out:
      - L25
      sources_out:
      - S3
      min_fault_a: 463.86320692036577
      sGroup: 5
    - lines_out:
      - L56
      sources_out:
      - S2
      min_fault_a: 462.45564753286527
      sGroup: 5
    - lines_out:
      - L12
      sources_out:
      - S3
      min_fault_a: 462.0314627439245
      sGroup: 5
    - lines_out:
      - L910
      sources_out:
      - S3
      min_fault_a: 462.02183827551966
      sGroup: 5
    - lines_out:
      - L15
      sources_out:
      - S8
      min_fault_a: 461.86244473978485
      sGroup: 5
    - lines_out:
      - L56
      sources_out:
      - S8
      min_fault_a: 460.9583182370188
      sGroup: 5
    - lines_out:
      - L56
      sources_out:
      - S3
      min_fault_a: 459.04873162206604
      sGroup: 5
    - lines_out:
      - L15
      sources_out:
      - S2
      min_fault_a: 457.44285840661894
      sGroup: 5
    - lines_out:
      - L15
      sources_out:
      - S3
      min_fault_a: 454.37732555828796
      sGroup: 5
    - lines_out:
      - L78
      sources_out:
      - S1
      min_fault_a: 447.5740904550051
      sGroup: 5
    - lines_out:
      - L56
      sources_out:
      - S6
      min_fault_a: 431.34468068698595
      sGroup: 5
  R613:
    relay: R613
    width_a: 70.0
    groups:
    - sGroup: 1
      lower_a: 657.846391935276
      upper_a: 727.846391935276
      StrVal: 373.1725653527305
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 2
      lower_a: 587.846391935276
      upper_a: 657.846391935276
      StrVal: 373.1725653527305
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 3
      lower_a: 517.846391935276
      upper_a: 587.846391935276
      StrVal: 373.1725653527305
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 4
      lower_a: 447.84639193527596
      upper_a: 517.846391935276
      StrVal: 373.1725653527305
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 5
      lower_a: 377.84639193527596
      upper_a: 447.84639193527596
      StrVal: 373.1725653527305
      TmMult: 0.025
      curve: standard inverse/IEC
    selection:
    - lines_out:
      - L914
      sources_out:
      - S6
      min_fault_a: 727.846391935276
      sGroup: 1
    - lines_out:
      - L1314
      sources_out:
      - S6
      min_fault_a: 694.7696822423093
      sGroup: 1
    - lines_out:
      - L612
      sources_out:
      - S6
      min_fault_a: 635.4947046077461
      sGroup: 2
    - lines_out:
      - L1213
      sources_out:
      - S6
      min_fault_a: 628.8636092588085
      sGroup: 2
    - lines_out:
      - L612
      sources_out:
      - S1
      min_fault_a: 624.3657773584846
      sGroup: 2
    - lines_out:
      - L612
      sources_out:
      - S8
      min_fault_a: 613.2917400102007
      sGroup: 2
    - lines_out:
      - L612
      sources_out:
      - S3
      min_fault_a: 609.0259359154635
      sGroup: 2
    - lines_out:
      - L612
      sources_out: []
      min_fault_a: 604.3722914838792
      sGroup: 2
    - lines_out:
      - L612
      sources_out:
      - S2
      min_fault_a: 603.9720782127142
      sGroup: 2
    - lines_out:
      - L914
      sources_out: []
      min_fault_a: 599.3615405181107
      sGroup: 2
    - lines_out:
      - L1213
      sources_out:
      - S1
      min_fault_a: 588.7036359403593
      sGroup: 2
    - lines_out:
      - L1213
      sources_out:
      - S8
      min_fault_a: 577.9290622571832
      sGroup: 3
    - lines_out:
      - L1213
      sources_out: []
      min_fault_a: 576.0433232131924
      sGroup: 3
    - lines_out:
      - L914
      sources_out:
      - S2
      min_fault_a: 575.9095830389804
      sGroup: 3
    - lines_out:
      - L1213
      sources_out:
      - S3
      min_fault_a: 573.7740775264629
      sGroup: 3
    - lines_out:
      - L1314
      sources_out: []
      min_fault_a: 570.7721569588437
      sGroup: 3
    - lines_out:
      - L1213
      sources_out:
      - S2
      min_fault_a: 568.5916770820232
      sGroup: 3
    - lines_out:
      - L914
      sources_out:
      - S3
      min_fault_a: 561.97150449016
      sGroup: 3
    - lines_out:
      - L914
      sources_out:
      - S8
      min_fault_a: 556.252742260147
      sGroup: 3
    - lines_out:
      - L1314
      sources_out:
      - S2
      min_fault_a: 551.9821759218166
      sGroup: 3
    - lines_out:
      - L1314
      sources_out:
      - S3
      min_fault_a: 542.778253905199
      sGroup: 3
    - lines_out:
      - L79
      sources_out:
      - S6
      min_fault_a: 540.0442267543049
      sGroup: 3
    - lines_out:
      - L1314
      sources_out:
      - S8
      min_fault_a: 534.6831108529165
      sGroup: 3
    - lines_out:
      - L611
      sources_out:
      - S8
      min_fault_a: 527.2332380308221
      sGroup: 3
    - lines_out:
      - L611
      sources_out:
      - S1
      min_fault_a: 525.0959290292218
      sGroup: 3
    - lines_out:
      - L611
      sources_out:
      - S3
      min_fault_a: 523.561476779911
      sGroup: 3
    - lines_out:
      - L47
      sources_out:
      - S6
      min_fault_a: 521.810062350934
      sGroup: 3
    - lines_out:
      - L611
      sources_out:
      - S2
      min_fault_a: 516.3513018722648
      sGroup: 4
    - lines_out:
      - L611
      sources_out: []
      min_fault_a: 514.6869593410075
      sGroup: 4
    - lines_out:
      - L914
      sources_out:
      - S1
      min_fault_a: 514.2593221630472
      sGroup: 4
    - lines_out:
      - L1011
      sources_out:
      - S8
      min_fault_a: 503.0136889523643
      sGroup: 4
    - lines_out:
      - L78
      sources_out:
      - S6
      min_fault_a: 500.7598676284143
      sGroup: 4
    - lines_out:
      - L1011
      sources_out:
      - S1
      min_fault_a: 499.96566581574814
      sGroup: 4
    - lines_out:
      - L1314
      sources_out:
      - S1
      min_fault_a: 495.50656734767614
      sGroup: 4
    - lines_out:
      - L79
      sources_out:
      - S1
      min_fault_a: 494.6731090141156
      sGroup: 4
    - lines_out:
      - L1011
      sources_out:
      - S3
      min_fault_a: 493.7156186222225
      sGroup: 4
    - lines_out:
      - L1011
      sources_out:
      - S2
      min_fault_a: 492.13291831083353
      sGroup: 4
    - lines_out:
      - L1011
      sources_out: []
      min_fault_a: 490.32505610575316
      sGroup: 4
    - lines_out:
      - L45
      sources_out:
      - S6
      min_fault_a: 488.976905385037
      sGroup: 4
    - lines_out:
      - L49
      sources_out:
      - S1
      min_fault_a: 487.0843261925786
      sGroup: 4
    - lines_out:
      - L34
      sources_out:
      - S1
      min_fault_a: 486.3523304681046
      sGroup: 4
    - lines_out:
      - L24
      sources_out:
      - S1
      min_fault_a: 486.289713322434
      sGroup: 4
    - lines_out:
      - L79
      sources_out: []
      min_fault_a: 483.61624301705234
      sGroup: 4
    - lines_out: []
      sources_out:
      - S1
      min_fault_a: 482.9774244249265
      sGroup: 4
    - lines_out:
      - L47
      sources_out:
      - S1
      min_fault_a: 482.97014257126835
      sGroup: 4
    - lines_out:
      - L45
      sources_out:
      - S1
      min_fault_a: 482.0221248260436
      sGroup: 4
    - lines_out:
      - L45
      sources_out:
      - S8
      min_fault_a: 481.5122365247362
      sGroup: 4
    - lines_out:
      - L12
      sources_out:
      - S1
      min_fault_a: 481.3012251707322
      sGroup: 4
    - lines_out:
      - L15
      sources_out:
      - S1
      min_fault_a: 481.3003597339008
      sGroup: 4
    - lines_out:
      - L56
      sources_out:
      - S1
      min_fault_a: 480.8915225241118
      sGroup: 4
    - lines_out:
      - L23
      sources_out:
      - S1
      min_fault_a: 480.16324817717515
      sGroup: 4
    - lines_out:
      - L47
      sources_out:
      - S8
      min_fault_a: 479.73038378451946
      sGroup: 4
    - lines_out:
      - L79
      sources_out:
      - S8
      min_fault_a: 479.71682373007195
      sGroup: 4
    - lines_out:
      - L79
      sources_out:
      - S3
      min_fault_a: 479.092951001812
      sGroup: 4
    - lines_out: []
      sources_out:
      - S8
      min_fault_a: 479.0607702156044
      sGroup: 4
    - lines_out:
      - L78
      sources_out: []
      min_fault_a: 479.0607677754893
      sGroup: 4
    - lines_out:
      - L78
      sources_out:
      - S8
      min_fault_a: 479.06076777548583
      sGroup: 4
    - lines_out:
      - L12
      sources_out:
      - S8
      min_fault_a: 479.04291575379705
      sGroup: 4
    - lines_out:
      - L25
      sources_out:
      - S1
      min_fault_a: 478.30913494939244
      sGroup: 4
    - lines_out:
      - L24
      sources_out:
      - S6
      min_fault_a: 478.273291815025
      sGroup: 4
    - lines_out:
      - L49
      sources_out:
      - S8
      min_fault_a: 477.7138411122244
      sGroup: 4
    - lines_out:
      - L23
      sources_out:
      - S8
      min_fault_a: 477.67473727591585
      sGroup: 4
    - lines_out:
      - L34
      sources_out:
      - S8
      min_fault_a: 477.6419536356525
      sGroup: 4
    - lines_out:
      - L24
      sources_out:
      - S8
      min_fault_a: 477.31833905201506
      sGroup: 4
    - lines_out:
      - L79
      sources_out:
      - S2
      min_fault_a: 476.6357877053612
      sGroup: 4
    - lines_out:
      - L34
      sources_out: []
      min_fault_a: 476.58376428621244
      sGroup: 4
    - lines_out:
      - L49
      sources_out: []
      min_fault_a: 476.44304350441087
      sGroup: 4
    - lines_out:
      - L78
      sources_out:
      - S3
      min_fault_a: 476.4230793492496
      sGroup: 4
    - lines_out:
      - L49
      sources_out:
      - S6
      min_fault_a: 476.3424172852824
      sGroup: 4
    - lines_out:
      - L45
      sources_out:
      - S3
      min_fault_a: 475.33160881006484
      sGroup: 4
    - lines_out:
      - L24
      sources_out: []
      min_fault_a: 475.232222252164
      sGroup: 4
    - lines_out:
      - L34
      sources_out:
      - S6
      min_fault_a: 474.64187123093257
      sGroup: 4
    - lines_out:
      - L24
      sources_out:
      - S3
      min_fault_a: 473.59866259405084
      sGroup: 4
    - lines_out:
      - L12
      sources_out: []
      min_fault_a: 473.2949119347917
      sGroup: 4
    - lines_out:
      - L45
      sources_out:
      - S2
      min_fault_a: 473.19274803146334
      sGroup: 4
    - lines_out:
      - L23
      sources_out:
      - S3
      min_fault_a: 473.04155783662105
      sGroup: 4
    - lines_out: []
      sources_out: []
      min_fault_a: 472.9709061164907
      sGroup: 4
    - lines_out:
      - L78
      sources_out:
      - S2
      min_fault_a: 472.85090561892275
      sGroup: 4
    - lines_out:
      - L47
      sources_out: []
      min_fault_a: 472.4555818061872
      sGroup: 4
    - lines_out: []
      sources_out:
      - S2
      min_fault_a: 472.3951517323449
      sGroup: 4
    - lines_out:
      - L49
      sources_out:
      - S3
      min_fault_a: 472.35518159350016
      sGroup: 4
    - lines_out:
      - L15
      sources_out: []
      min_fault_a: 471.7984463684539
      sGroup: 4
    - lines_out:
      - L45
      sources_out: []
      min_fault_a: 471.3443618680794
      sGroup: 4
    - lines_out:
      - L25
      sources_out:
      - S2
      min_fault_a: 471.1702930646432
      sGroup: 4
    - lines_out:
      - L47
      sources_out:
      - S2
      min_fault_a: 471.09604941473333
      sGroup: 4
    - lines_out:
      - L23
      sources_out: []
      min_fault_a: 471.06487584879216
      sGroup: 4
    - lines_out: []
      sources_out:
      - S3
      min_fault_a: 470.1074713711718
      sGroup: 4
    - lines_out:
      - L23
      sources_out:
      - S2
      min_fault_a: 469.9977960055697
      sGroup: 4
    - lines_out:
      - L34
      sources_out:
      - S2
      min_fault_a: 469.9074100853655
      sGroup: 4
    - lines_out:
      - L56
      sources_out: []
      min_fault_a: 469.787075664805
      sGroup: 4
    - lines_out:
      - L12
      sources_out:
      - S3
      min_fault_a: 469.65834199583213
      sGroup: 4
    - lines_out:
      - L34
      sources_out:
      - S3
      min_fault_a: 469.6503107906515
      sGroup: 4
    - lines_out:
      - L49
      sources_out:
      - S2
      min_fault_a: 469.60472430138896
      sGroup: 4
    - lines_out: []
      sources_out:
      - S6
      min_fault_a: 469.0782952844775
      sGroup: 4
    - lines_out:
      - L25
      sources_out:
      - S8
      min_fault_a: 468.4195335321739
      sGroup: 4
    - lines_out:
      - L25
      sources_out: []
      min_fault_a: 468.29452880560217
      sGroup: 4
    - lines_out:
      - L25
      sources_out:
      - S3
      min_fault_a: 467.72249983222486
      sGroup: 4
    - lines_out:
      - L47
      sources_out:
      - S3
      min_fault_a: 467.71347361822524
      sGroup: 4
    - lines_out:
      - L24
      sources_out:
      - S2
      min_fault_a: 467.6895187049763
      sGroup: 4
    - lines_out:
      - L56
      sources_out:
      - S2
      min_fault_a: 466.8889552288287
      sGroup: 4
    - lines_out:
      - L15
      sources_out:
      - S8
      min_fault_a: 466.36514844914024
      sGroup: 4
    - lines_out:
      - L12
      sources_out:
      - S2
      min_fault_a: 466.2446900875246
      sGroup: 4
    - lines_out:
      - L56
      sources_out:
      - S8
      min_fault_a: 465.845922276426
      sGroup: 4
    - lines_out:
      - L23
      sources_out:
      - S6
      min_fault_a: 464.5529673954949
      sGroup: 4
    - lines_out:
      - L56
      sources_out:
      - S3
      min_fault_a: 464.5182988417145
      sGroup: 4
    - lines_out:
      - L910
      sources_out:
      - S1
      min_fault_a: 462.13350080987675
      sGroup: 4
    - lines_out:
      - L910
      sources_out:
      - S8
      min_fault_a: 460.16877490020624
      sGroup: 4
    - lines_out:
      - L15
      sources_out:
      - S2
      min_fault_a: 458.14924787174823
      sGroup: 4
    - lines_out:
      - L15
      sources_out:
      - S3
      min_fault_a: 457.93401822579796
      sGroup: 4
    - lines_out:
      - L25
      sources_out:
      - S6
      min_fault_a: 457.59069479056626
      sGroup: 4
    - lines_out:
      - L910
      sources_out:
      - S3
      min_fault_a: 456.85520363425553
      sGroup: 4
    - lines_out:
      - L78
      sources_out:
      - S1
      min_fault_a: 454.86430295660955
      sGroup: 4
    - lines_out:
      - L910
      sources_out: []
      min_fault_a: 452.92631005329713
      sGroup: 4
    - lines_out:
      - L910
      sources_out:
      - S2
      min_fault_a: 449.2785892854958
      sGroup: 4
    - lines_out:
      - L12
      sources_out:
      - S6
      min_fault_a: 447.9148212637139
      sGroup: 4
    - lines_out:
      - L611
      sources_out:
      - S6
      min_fault_a: 418.17459590853065
      sGroup: 5
    - lines_out:
      - L1011
      sources_out:
      - S6
      min_fault_a: 413.40037438589707
      sGroup: 5
    - lines_out:
      - L910
      sources_out:
      - S6
      min_fault_a: 410.42216479871905
      sGroup: 5
  R65:
    relay: R65
    width_a: 43.848886683762586
    groups:
    - sGroup: 1
      lower_a: 438.48886683762584
      upper_a: 482.33775352138844
      StrVal: 438.48886683762584
      TmMult: 0.025
      curve: standard inverse/IEC
    selection: []
  R74:
    relay: R74
    width_a: 50.0
    groups:
    - sGroup: 1
      lower_a: 481.0978055766851
      upper_a: 531.0978055766851
      StrVal: 303.4010438286651
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 2
      lower_a: 381.0978055766851
      upper_a: 431.0978055766851
      StrVal: 303.4010438286651
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 3
      lower_a: 331.0978055766851
      upper_a: 381.0978055766851
      StrVal: 303.4010438286651
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 4
      lower_a: 281.0978055766851
      upper_a: 331.0978055766851
      StrVal: 281.0978055766851
      TmMult: 0.025
      curve: standard inverse/IEC
    selection:
    - lines_out:
      - L79
      sources_out:
      - S1
      min_fault_a: 531.0978055766851
      sGroup: 1
    - lines_out:
      - L79
      sources_out: []
      min_fault_a: 524.9449249131202
      sGroup: 1
    - lines_out:
      - L79
      sources_out:
      - S2
      min_fault_a: 522.1513454827409
      sGroup: 1
    - lines_out:
      - L79
      sources_out:
      - S3
      min_fault_a: 519.9389672186119
      sGroup: 1
    - lines_out:
      - L79
      sources_out:
      - S6
      min_fault_a: 519.1281921674395
      sGroup: 1
    - lines_out:
      - L45
      sources_out:
      - S3
      min_fault_a: 428.1003716652779
      sGroup: 2
    - lines_out:
      - L24
      sources_out:
      - S3
      min_fault_a: 426.77907036880913
      sGroup: 2
    - lines_out:
      - L49
      sources_out:
      - S3
      min_fault_a: 425.848457356226
      sGroup: 2
    - lines_out:
      - L23
      sources_out:
      - S3
      min_fault_a: 425.57892564883775
      sGroup: 2
    - lines_out:
      - L12
      sources_out:
      - S3
      min_fault_a: 424.3601691718156
      sGroup: 2
    - lines_out: []
      sources_out:
      - S3
      min_fault_a: 419.6531310453023
      sGroup: 2
    - lines_out:
      - L1213
      sources_out:
      - S3
      min_fault_a: 418.75785082432
      sGroup: 2
    - lines_out:
      - L34
      sources_out:
      - S3
      min_fault_a: 418.74441079608204
      sGroup: 2
    - lines_out:
      - L34
      sources_out:
      - S2
      min_fault_a: 417.5879205145301
      sGroup: 2
    - lines_out:
      - L56
      sources_out:
      - S3
      min_fault_a: 417.078449298444
      sGroup: 2
    - lines_out:
      - L25
      sources_out:
      - S3
      min_fault_a: 416.4733388025568
      sGroup: 2
    - lines_out:
      - L34
      sources_out:
      - S1
      min_fault_a: 416.1257670267389
      sGroup: 2
    - lines_out:
      - L910
      sources_out:
      - S3
      min_fault_a: 416.120311037377
      sGroup: 2
    - lines_out:
      - L56
      sources_out:
      - S2
      min_fault_a: 415.8451031432313
      sGroup: 2
    - lines_out:
      - L612
      sources_out:
      - S3
      min_fault_a: 415.8223144000137
      sGroup: 2
    - lines_out:
      - L56
      sources_out: []
      min_fault_a: 414.3968801016535
      sGroup: 2
    - lines_out:
      - L12
      sources_out:
      - S2
      min_fault_a: 414.28398681478427
      sGroup: 2
    - lines_out:
      - L24
      sources_out:
      - S1
      min_fault_a: 414.16817627874866
      sGroup: 2
    - lines_out:
      - L910
      sources_out:
      - S1
      min_fault_a: 413.874268319684
      sGroup: 2
    - lines_out:
      - L34
      sources_out: []
      min_fault_a: 413.6865675476668
      sGroup: 2
    - lines_out:
      - L24
      sources_out:
      - S2
      min_fault_a: 412.9490880057896
      sGroup: 2
    - lines_out:
      - L914
      sources_out:
      - S3
      min_fault_a: 412.4268088777894
      sGroup: 2
    - lines_out:
      - L45
      sources_out:
      - S2
      min_fault_a: 412.097486657893
      sGroup: 2
    - lines_out:
      - L56
      sources_out:
      - S1
      min_fault_a: 411.7806627247645
      sGroup: 2
    - lines_out:
      - L613
      sources_out:
      - S3
      min_fault_a: 411.6587597106435
      sGroup: 2
    - lines_out:
      - L910
      sources_out: []
      min_fault_a: 410.831799953643
      sGroup: 2
    - lines_out: []
      sources_out:
      - S2
      min_fault_a: 410.7726287370705
      sGroup: 2
    - lines_out:
      - L24
      sources_out: []
      min_fault_a: 410.77131103127215
      sGroup: 2
    - lines_out:
      - L914
      sources_out:
      - S1
      min_fault_a: 410.7267212385243
      sGroup: 2
    - lines_out:
      - L49
      sources_out:
      - S2
      min_fault_a: 410.6893541472443
      sGroup: 2
    - lines_out:
      - L15
      sources_out:
      - S3
      min_fault_a: 410.5774828256863
      sGroup: 2
    - lines_out:
      - L1213
      sources_out:
      - S2
      min_fault_a: 410.02208481029396
      sGroup: 2
    - lines_out:
      - L25
      sources_out:
      - S2
      min_fault_a: 409.1537646897639
      sGroup: 2
    - lines_out:
      - L910
      sources_out:
      - S2
      min_fault_a: 409.1142500232402
      sGroup: 2
    - lines_out:
      - L1011
      sources_out:
      - S3
      min_fault_a: 408.7441294862535
      sGroup: 2
    - lines_out: []
      sources_out:
      - S1
      min_fault_a: 408.72174698746255
      sGroup: 2
    - lines_out:
      - L49
      sources_out:
      - S1
      min_fault_a: 408.57783373181155
      sGroup: 2
    - lines_out:
      - L1213
      sources_out:
      - S1
      min_fault_a: 408.0701306969973
      sGroup: 2
    - lines_out:
      - L914
      sources_out: []
      min_fault_a: 407.7267712904482
      sGroup: 2
    - lines_out:
      - L45
      sources_out:
      - S1
      min_fault_a: 407.36239576125615
      sGroup: 2
    - lines_out:
      - L612
      sources_out:
      - S2
      min_fault_a: 407.0581397110768
      sGroup: 2
    - lines_out:
      - L15
      sources_out:
      - S1
      min_fault_a: 406.4908802304973
      sGroup: 2
    - lines_out:
      - L12
      sources_out:
      - S1
      min_fault_a: 406.4908267677965
      sGroup: 2
    - lines_out:
      - L1314
      sources_out:
      - S3
      min_fault_a: 406.41531569533873
      sGroup: 2
    - lines_out: []
      sources_out: []
      min_fault_a: 406.1294805867124
      sGroup: 2
    - lines_out:
      - L23
      sources_out:
      - S2
      min_fault_a: 406.0122127175709
      sGroup: 2
    - lines_out:
      - L914
      sources_out:
      - S2
      min_fault_a: 405.77410981744623
      sGroup: 2
    - lines_out:
      - L1213
      sources_out: []
      min_fault_a: 405.4683838178247
      sGroup: 2
    - lines_out:
      - L15
      sources_out: []
      min_fault_a: 405.2557853808867
      sGroup: 2
    - lines_out:
      - L612
      sources_out:
      - S1
      min_fault_a: 405.0552244688839
      sGroup: 2
    - lines_out:
      - L23
      sources_out:
      - S1
      min_fault_a: 405.0361076967794
      sGroup: 2
    - lines_out:
      - L15
      sources_out:
      - S2
      min_fault_a: 404.3622872834267
      sGroup: 2
    - lines_out:
      - L45
      sources_out: []
      min_fault_a: 403.56238974636494
      sGroup: 2
    - lines_out:
      - L12
      sources_out: []
      min_fault_a: 403.5608839043103
      sGroup: 2
    - lines_out:
      - L613
      sources_out:
      - S2
      min_fault_a: 403.2103577753811
      sGroup: 2
    - lines_out:
      - L25
      sources_out:
      - S1
      min_fault_a: 402.5003879141719
      sGroup: 2
    - lines_out:
      - L612
      sources_out: []
      min_fault_a: 402.4717970989912
      sGroup: 2
    - lines_out:
      - L23
      sources_out: []
      min_fault_a: 402.33292555145573
      sGroup: 2
    - lines_out:
      - L49
      sources_out: []
      min_fault_a: 401.8116174874576
      sGroup: 2
    - lines_out:
      - L1011
      sources_out:
      - S2
      min_fault_a: 401.5974427488126
      sGroup: 2
    - lines_out:
      - L613
      sources_out:
      - S1
      min_fault_a: 401.3618288144591
      sGroup: 2
    - lines_out:
      - L1011
      sources_out:
      - S1
      min_fault_a: 400.7255267194269
      sGroup: 2
    - lines_out:
      - L25
      sources_out: []
      min_fault_a: 399.9033968367396
      sGroup: 2
    - lines_out:
      - L1314
      sources_out:
      - S2
      min_fault_a: 399.63394939255375
      sGroup: 2
    - lines_out:
      - L1314
      sources_out:
      - S1
      min_fault_a: 399.0097826200768
      sGroup: 2
    - lines_out:
      - L613
      sources_out: []
      min_fault_a: 398.8081761036427
      sGroup: 2
    - lines_out:
      - L1011
      sources_out: []
      min_fault_a: 398.02511563182884
      sGroup: 2
    - lines_out:
      - L1314
      sources_out: []
      min_fault_a: 396.287332237408
      sGroup: 2
    - lines_out:
      - L611
      sources_out:
      - S3
      min_fault_a: 392.9796237934608
      sGroup: 2
    - lines_out:
      - L79
      sources_out:
      - S8
      min_fault_a: 385.85774761305953
      sGroup: 2
    - lines_out:
      - L611
      sources_out:
      - S2
      min_fault_a: 385.66844597884995
      sGroup: 2
    - lines_out:
      - L611
      sources_out:
      - S1
      min_fault_a: 384.3710851023947
      sGroup: 2
    - lines_out:
      - L611
      sources_out: []
      min_fault_a: 381.91052956071815
      sGroup: 2
    - lines_out:
      - L49
      sources_out:
      - S8
      min_fault_a: 374.18712193729283
      sGroup: 3
    - lines_out:
      - L910
      sources_out:
      - S6
      min_fault_a: 334.9120766765927
      sGroup: 3
    - lines_out:
      - L914
      sources_out:
      - S6
      min_fault_a: 334.76151743071586
      sGroup: 3
    - lines_out:
      - L1314
      sources_out:
      - S6
      min_fault_a: 328.8605070114242
      sGroup: 4
    - lines_out:
      - L1011
      sources_out:
      - S6
      min_fault_a: 327.66051900443574
      sGroup: 4
    - lines_out:
      - L24
      sources_out:
      - S6
      min_fault_a: 327.3790115203777
      sGroup: 4
    - lines_out:
      - L34
      sources_out:
      - S6
      min_fault_a: 326.36533757878493
      sGroup: 4
    - lines_out:
      - L78
      sources_out:
      - S3
      min_fault_a: 325.6955785771741
      sGroup: 4
    - lines_out:
      - L1213
      sources_out:
      - S6
      min_fault_a: 322.4453886567171
      sGroup: 4
    - lines_out:
      - L34
      sources_out:
      - S8
      min_fault_a: 322.0677995746641
      sGroup: 4
    - lines_out: []
      sources_out:
      - S6
      min_fault_a: 321.9601569223169
      sGroup: 4
    - lines_out:
      - L24
      sources_out:
      - S8
      min_fault_a: 321.3001294931348
      sGroup: 4
    - lines_out:
      - L23
      sources_out:
      - S6
      min_fault_a: 320.2074560390527
      sGroup: 4
    - lines_out:
      - L12
      sources_out:
      - S6
      min_fault_a: 320.0912771022883
      sGroup: 4
    - lines_out:
      - L45
      sources_out:
      - S6
      min_fault_a: 320.0385291810141
      sGroup: 4
    - lines_out:
      - L45
      sources_out:
      - S8
      min_fault_a: 317.4910779556592
      sGroup: 4
    - lines_out:
      - L78
      sources_out:
      - S2
      min_fault_a: 317.40530115567634
      sGroup: 4
    - lines_out:
      - L612
      sources_out:
      - S6
      min_fault_a: 314.07530428829784
      sGroup: 4
    - lines_out:
      - L910
      sources_out:
      - S8
      min_fault_a: 314.0296273416642
      sGroup: 4
    - lines_out:
      - L12
      sources_out:
      - S8
      min_fault_a: 313.74321152798404
      sGroup: 4
    - lines_out:
      - L78
      sources_out:
      - S8
      min_fault_a: 313.60766161913654
      sGroup: 4
    - lines_out:
      - L78
      sources_out: []
      min_fault_a: 313.60766161913546
      sGroup: 4
    - lines_out: []
      sources_out:
      - S8
      min_fault_a: 313.6076290203783
      sGroup: 4
    - lines_out:
      - L613
      sources_out:
      - S6
      min_fault_a: 313.1814306770787
      sGroup: 4
    - lines_out:
      - L1213
      sources_out:
      - S8
      min_fault_a: 312.6851572694974
      sGroup: 4
    - lines_out:
      - L23
      sources_out:
      - S8
      min_fault_a: 311.0057176769297
      sGroup: 4
    - lines_out:
      - L914
      sources_out:
      - S8
      min_fault_a: 310.29432631817053
      sGroup: 4
    - lines_out:
      - L612
      sources_out:
      - S8
      min_fault_a: 309.6976866677447
      sGroup: 4
    - lines_out:
      - L56
      sources_out:
      - S8
      min_fault_a: 308.6222736979975
      sGroup: 4
    - lines_out:
      - L15
      sources_out:
      - S8
      min_fault_a: 307.5722176374045
      sGroup: 4
    - lines_out:
      - L25
      sources_out:
      - S8
      min_fault_a: 307.0556654867642
      sGroup: 4
    - lines_out:
      - L611
      sources_out:
      - S6
      min_fault_a: 306.51372408553823
      sGroup: 4
    - lines_out:
      - L25
      sources_out:
      - S6
      min_fault_a: 306.2064880225094
      sGroup: 4
    - lines_out:
      - L78
      sources_out:
      - S1
      min_fault_a: 305.64487104227277
      sGroup: 4
    - lines_out:
      - L613
      sources_out:
      - S8
      min_fault_a: 305.4321357605613
      sGroup: 4
  R78:
    relay: R78
    width_a: 96.45010212742734
    groups:
    - sGroup: 1
      lower_a: 964.5010212742734
      upper_a: 1060.9511234017007
      StrVal: 964.5010212742734
      TmMult: 0.025
      curve: standard inverse/IEC
    selection: []
  R79:
    relay: R79
    width_a: 70.0
    groups:
    - sGroup: 1
      lower_a: 647.1568431793281
      upper_a: 717.1568431793281
      StrVal: 557.2475870473379
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 2
      lower_a: 577.1568431793281
      upper_a: 647.1568431793281
      StrVal: 557.2475870473379
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 3
      lower_a: 507.1568431793281
      upper_a: 577.1568431793281
      StrVal: 507.1568431793281
      TmMult: 0.025
      curve: standard inverse/IEC
    selection:
    - lines_out:
      - L49
      sources_out:
      - S6
      min_fault_a: 717.1568431793281
      sGroup: 1
    - lines_out:
      - L49
      sources_out:
      - S8
      min_fault_a: 707.0084775572748
      sGroup: 1
    - lines_out:
      - L56
      sources_out:
      - S6
      min_fault_a: 658.3424392281389
      sGroup: 1
    - lines_out:
      - L49
      sources_out: []
      min_fault_a: 619.5678666863666
      sGroup: 2
    - lines_out:
      - L49
      sources_out:
      - S2
      min_fault_a: 595.3459787792266
      sGroup: 2
    - lines_out:
      - L49
      sources_out:
      - S1
      min_fault_a: 592.2549158209384
      sGroup: 2
    - lines_out:
      - L25
      sources_out:
      - S6
      min_fault_a: 590.416308125792
      sGroup: 2
    - lines_out:
      - L611
      sources_out:
      - S6
      min_fault_a: 589.6674905219702
      sGroup: 2
    - lines_out:
      - L613
      sources_out:
      - S6
      min_fault_a: 583.5554830681498
      sGroup: 2
    - lines_out:
      - L23
      sources_out:
      - S6
      min_fault_a: 582.921955496272
      sGroup: 2
    - lines_out:
      - L612
      sources_out:
      - S6
      min_fault_a: 582.6782696892296
      sGroup: 2
    - lines_out: []
      sources_out:
      - S6
      min_fault_a: 580.4876650933807
      sGroup: 2
    - lines_out:
      - L1213
      sources_out:
      - S6
      min_fault_a: 580.0418677820402
      sGroup: 2
    - lines_out:
      - L15
      sources_out:
      - S6
      min_fault_a: 577.2636300399323
      sGroup: 2
    - lines_out:
      - L1011
      sources_out:
      - S6
      min_fault_a: 575.1402220614962
      sGroup: 3
    - lines_out:
      - L1314
      sources_out:
      - S6
      min_fault_a: 574.0036097131583
      sGroup: 3
    - lines_out:
      - L45
      sources_out:
      - S6
      min_fault_a: 569.1910504821825
      sGroup: 3
    - lines_out:
      - L12
      sources_out:
      - S6
      min_fault_a: 565.3817793952356
      sGroup: 3
    - lines_out:
      - L914
      sources_out:
      - S6
      min_fault_a: 560.1025760885898
      sGroup: 3
    - lines_out:
      - L910
      sources_out:
      - S6
      min_fault_a: 559.8238709775587
      sGroup: 3
    - lines_out:
      - L34
      sources_out:
      - S6
      min_fault_a: 559.016376745481
      sGroup: 3
    - lines_out:
      - L24
      sources_out:
      - S6
      min_fault_a: 557.7884318225446
      sGroup: 3
  R87:
    relay: R87
    width_a: 96.45010212742734
    groups:
    - sGroup: 1
      lower_a: 964.5010212742734
      upper_a: 1060.9511234017007
      StrVal: 964.5010212742734
      TmMult: 0.025
      curve: standard inverse/IEC
    selection: []
  R910:
    relay: R910
    width_a: 110.0
    groups:
    - sGroup: 1
      lower_a: 994.9189235125066
      upper_a: 1104.9189235125066
      StrVal: 497.4594617562533
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 2
      lower_a: 884.9189235125066
      upper_a: 994.9189235125066
      StrVal: 442.4594617562533
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 3
      lower_a: 774.9189235125066
      upper_a: 884.9189235125066
      StrVal: 387.4594617562533
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 4
      lower_a: 664.9189235125066
      upper_a: 774.9189235125066
      StrVal: 368.2129977637235
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 5
      lower_a: 554.9189235125066
      upper_a: 664.9189235125066
      StrVal: 368.2129977637235
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 6
      lower_a: 444.9189235125066
      upper_a: 554.9189235125066
      StrVal: 368.2129977637235
      TmMult: 0.025
      curve: standard inverse/IEC
    selection:
    - lines_out:
      - L611
      sources_out:
      - S8
      min_fault_a: 1104.9189235125066
      sGroup: 1
    - lines_out:
      - L1011
      sources_out:
      - S8
      min_fault_a: 1055.7700085978772
      sGroup: 1
    - lines_out:
      - L611
      sources_out: []
      min_fault_a: 1030.0361422024193
      sGroup: 1
    - lines_out:
      - L611
      sources_out:
      - S1
      min_fault_a: 993.2510365773638
      sGroup: 2
    - lines_out:
      - L611
      sources_out:
      - S2
      min_fault_a: 992.2528298229895
      sGroup: 2
    - lines_out:
      - L1011
      sources_out: []
      min_fault_a: 977.1529338129355
      sGroup: 2
    - lines_out:
      - L611
      sources_out:
      - S3
      min_fault_a: 953.937957077036
      sGroup: 2
    - lines_out:
      - L611
      sources_out:
      - S6
      min_fault_a: 951.6647614962668
      sGroup: 2
    - lines_out:
      - L1011
      sources_out:
      - S2
      min_fault_a: 937.1374482309222
      sGroup: 2
    - lines_out:
      - L1011
      sources_out:
      - S1
      min_fault_a: 936.4568174129707
      sGroup: 2
    - lines_out:
      - L1011
      sources_out:
      - S6
      min_fault_a: 906.7346981937384
      sGroup: 2
    - lines_out:
      - L1011
      sources_out:
      - S3
      min_fault_a: 900.1291552448075
      sGroup: 2
    - lines_out:
      - L78
      sources_out:
      - S6
      min_fault_a: 791.2815617876435
      sGroup: 3
    - lines_out:
      - L56
      sources_out:
      - S8
      min_fault_a: 782.9823960861767
      sGroup: 3
    - lines_out:
      - L56
      sources_out:
      - S6
      min_fault_a: 778.219657605783
      sGroup: 3
    - lines_out:
      - L25
      sources_out:
      - S6
      min_fault_a: 742.0916672497896
      sGroup: 4
    - lines_out:
      - L47
      sources_out:
      - S6
      min_fault_a: 731.1875139613518
      sGroup: 4
    - lines_out:
      - L25
      sources_out:
      - S8
      min_fault_a: 724.0177811081147
      sGroup: 4
    - lines_out:
      - L79
      sources_out:
      - S6
      min_fault_a: 722.0296796283343
      sGroup: 4
    - lines_out: []
      sources_out:
      - S6
      min_fault_a: 719.8520966813786
      sGroup: 4
    - lines_out:
      - L612
      sources_out:
      - S6
      min_fault_a: 719.2841214904425
      sGroup: 4
    - lines_out:
      - L23
      sources_out:
      - S6
      min_fault_a: 718.4923639867646
      sGroup: 4
    - lines_out:
      - L1213
      sources_out:
      - S6
      min_fault_a: 717.9245691671473
      sGroup: 4
    - lines_out:
      - L613
      sources_out:
      - S6
      min_fault_a: 715.4585669904345
      sGroup: 4
    - lines_out:
      - L56
      sources_out: []
      min_fault_a: 710.074781932711
      sGroup: 4
    - lines_out:
      - L613
      sources_out:
      - S8
      min_fault_a: 699.5364161590891
      sGroup: 4
    - lines_out:
      - L914
      sources_out:
      - S6
      min_fault_a: 697.8735427610071
      sGroup: 4
    - lines_out:
      - L1314
      sources_out:
      - S6
      min_fault_a: 697.0796299973866
      sGroup: 4
    - lines_out: []
      sources_out:
      - S8
      min_fault_a: 696.9480264410789
      sGroup: 4
    - lines_out:
      - L78
      sources_out: []
      min_fault_a: 696.9480130179284
      sGroup: 4
    - lines_out:
      - L78
      sources_out:
      - S8
      min_fault_a: 696.9480130179271
      sGroup: 4
    - lines_out:
      - L23
      sources_out:
      - S8
      min_fault_a: 696.2266840231841
      sGroup: 4
    - lines_out:
      - L612
      sources_out:
      - S8
      min_fault_a: 695.3449819942342
      sGroup: 4
    - lines_out:
      - L1213
      sources_out:
      - S8
      min_fault_a: 694.7955172501478
      sGroup: 4
    - lines_out:
      - L45
      sources_out:
      - S6
      min_fault_a: 676.8944934423354
      sGroup: 4
    - lines_out:
      - L1314
      sources_out:
      - S8
      min_fault_a: 676.5366326730333
      sGroup: 4
    - lines_out:
      - L56
      sources_out:
      - S2
      min_fault_a: 675.8758158283332
      sGroup: 4
    - lines_out:
      - L914
      sources_out:
      - S8
      min_fault_a: 675.472841559818
      sGroup: 4
    - lines_out:
      - L47
      sources_out: []
      min_fault_a: 673.4787118529451
      sGroup: 4
    - lines_out:
      - L78
      sources_out:
      - S2
      min_fault_a: 669.4650936691644
      sGroup: 4
    - lines_out:
      - L25
      sources_out:
      - S1
      min_fault_a: 668.4217989018257
      sGroup: 4
    - lines_out:
      - L23
      sources_out:
      - S1
      min_fault_a: 667.355654738629
      sGroup: 4
    - lines_out:
      - L25
      sources_out: []
      min_fault_a: 666.2574636575314
      sGroup: 4
    - lines_out:
      - L12
      sources_out:
      - S1
      min_fault_a: 665.9677330804766
      sGroup: 4
    - lines_out:
      - L15
      sources_out:
      - S1
      min_fault_a: 665.9608656432789
      sGroup: 4
    - lines_out: []
      sources_out:
      - S1
      min_fault_a: 664.7164135594934
      sGroup: 5
    - lines_out:
      - L56
      sources_out:
      - S1
      min_fault_a: 664.3318374671125
      sGroup: 5
    - lines_out:
      - L12
      sources_out:
      - S6
      min_fault_a: 663.1441912108382
      sGroup: 5
    - lines_out:
      - L47
      sources_out:
      - S1
      min_fault_a: 662.9041744099393
      sGroup: 5
    - lines_out:
      - L12
      sources_out:
      - S8
      min_fault_a: 661.478903950666
      sGroup: 5
    - lines_out:
      - L34
      sources_out:
      - S6
      min_fault_a: 659.1245907687709
      sGroup: 5
    - lines_out:
      - L1213
      sources_out:
      - S1
      min_fault_a: 656.809687971223
      sGroup: 5
    - lines_out:
      - L612
      sources_out:
      - S1
      min_fault_a: 656.7583186457425
      sGroup: 5
    - lines_out:
      - L12
      sources_out: []
      min_fault_a: 653.9610648495117
      sGroup: 5
    - lines_out:
      - L45
      sources_out:
      - S1
      min_fault_a: 653.9129754366497
      sGroup: 5
    - lines_out:
      - L47
      sources_out:
      - S2
      min_fault_a: 653.6815213862604
      sGroup: 5
    - lines_out:
      - L49
      sources_out:
      - S6
      min_fault_a: 653.0697247712907
      sGroup: 5
    - lines_out:
      - L45
      sources_out:
      - S8
      min_fault_a: 652.2539318954144
      sGroup: 5
    - lines_out:
      - L613
      sources_out:
      - S1
      min_fault_a: 651.4392244288213
      sGroup: 5
    - lines_out:
      - L23
      sources_out: []
      min_fault_a: 650.4727629273392
      sGroup: 5
    - lines_out:
      - L24
      sources_out:
      - S6
      min_fault_a: 649.9707669136405
      sGroup: 5
    - lines_out: []
      sources_out: []
      min_fault_a: 645.63350380333
      sGroup: 5
    - lines_out:
      - L15
      sources_out: []
      min_fault_a: 643.5599751165279
      sGroup: 5
    - lines_out:
      - L15
      sources_out:
      - S6
      min_fault_a: 643.4038620942439
      sGroup: 5
    - lines_out:
      - L1213
      sources_out: []
      min_fault_a: 643.219723879474
      sGroup: 5
    - lines_out:
      - L612
      sources_out: []
      min_fault_a: 641.2875796662951
      sGroup: 5
    - lines_out:
      - L613
      sources_out: []
      min_fault_a: 641.1670069348213
      sGroup: 5
    - lines_out:
      - L23
      sources_out:
      - S2
      min_fault_a: 640.7696193594892
      sGroup: 5
    - lines_out:
      - L45
      sources_out: []
      min_fault_a: 640.7619533765002
      sGroup: 5
    - lines_out:
      - L24
      sources_out:
      - S1
      min_fault_a: 637.1458381970103
      sGroup: 5
    - lines_out:
      - L47
      sources_out:
      - S3
      min_fault_a: 636.2859260597809
      sGroup: 5
    - lines_out:
      - L15
      sources_out:
      - S8
      min_fault_a: 634.9639855613434
      sGroup: 5
    - lines_out:
      - L24
      sources_out:
      - S8
      min_fault_a: 632.2011455541328
      sGroup: 5
    - lines_out:
      - L34
      sources_out:
      - S8
      min_fault_a: 631.7504170013638
      sGroup: 5
    - lines_out:
      - L34
      sources_out:
      - S1
      min_fault_a: 631.2592677419246
      sGroup: 5
    - lines_out:
      - L49
      sources_out:
      - S8
      min_fault_a: 631.0643708645495
      sGroup: 5
    - lines_out:
      - L56
      sources_out:
      - S3
      min_fault_a: 629.740553294516
      sGroup: 5
    - lines_out:
      - L79
      sources_out: []
      min_fault_a: 629.6545040157755
      sGroup: 5
    - lines_out:
      - L25
      sources_out:
      - S2
      min_fault_a: 628.6700524477878
      sGroup: 5
    - lines_out: []
      sources_out:
      - S2
      min_fault_a: 627.4350166770554
      sGroup: 5
    - lines_out:
      - L47
      sources_out:
      - S8
      min_fault_a: 623.3559718561513
      sGroup: 5
    - lines_out:
      - L1213
      sources_out:
      - S2
      min_fault_a: 623.1495046028888
      sGroup: 5
    - lines_out:
      - L15
      sources_out:
      - S2
      min_fault_a: 622.8747611428953
      sGroup: 5
    - lines_out:
      - L24
      sources_out: []
      min_fault_a: 621.5984931431175
      sGroup: 5
    - lines_out:
      - L612
      sources_out:
      - S2
      min_fault_a: 618.7413540450634
      sGroup: 5
    - lines_out:
      - L12
      sources_out:
      - S2
      min_fault_a: 617.4673377247314
      sGroup: 5
    - lines_out:
      - L45
      sources_out:
      - S2
      min_fault_a: 617.4093865098043
      sGroup: 5
    - lines_out:
      - L34
      sources_out: []
      min_fault_a: 616.8735248125287
      sGroup: 5
    - lines_out:
      - L613
      sources_out:
      - S2
      min_fault_a: 616.5870818814484
      sGroup: 5
    - lines_out:
      - L25
      sources_out:
      - S3
      min_fault_a: 615.3223569613137
      sGroup: 5
    - lines_out: []
      sources_out:
      - S3
      min_fault_a: 613.4907957006021
      sGroup: 5
    - lines_out:
      - L24
      sources_out:
      - S2
      min_fault_a: 612.7839987121923
      sGroup: 5
    - lines_out:
      - L79
      sources_out:
      - S2
      min_fault_a: 610.9371622519762
      sGroup: 5
    - lines_out:
      - L1314
      sources_out: []
      min_fault_a: 608.838755313171
      sGroup: 5
    - lines_out:
      - L23
      sources_out:
      - S3
      min_fault_a: 605.307449482547
      sGroup: 5
    - lines_out:
      - L1213
      sources_out:
      - S3
      min_fault_a: 605.224972973481
      sGroup: 5
    - lines_out:
      - L612
      sources_out:
      - S3
      min_fault_a: 604.401086031904
      sGroup: 5
    - lines_out:
      - L914
      sources_out: []
      min_fault_a: 603.7007514549094
      sGroup: 5
    - lines_out:
      - L15
      sources_out:
      - S3
      min_fault_a: 602.7210052669992
      sGroup: 5
    - lines_out:
      - L613
      sources_out:
      - S3
      min_fault_a: 600.468184178207
      sGroup: 5
    - lines_out:
      - L34
      sources_out:
      - S2
      min_fault_a: 600.1106893080474
      sGroup: 5
    - lines_out:
      - L49
      sources_out:
      - S1
      min_fault_a: 600.0681407379352
      sGroup: 5
    - lines_out:
      - L12
      sources_out:
      - S3
      min_fault_a: 599.7305872968288
      sGroup: 5
    - lines_out:
      - L34
      sources_out:
      - S3
      min_fault_a: 599.3844742887985
      sGroup: 5
    - lines_out:
      - L78
      sources_out:
      - S3
      min_fault_a: 597.1613719546717
      sGroup: 5
    - lines_out:
      - L45
      sources_out:
      - S3
      min_fault_a: 591.9003886129469
      sGroup: 5
    - lines_out:
      - L79
      sources_out:
      - S1
      min_fault_a: 589.484426787902
      sGroup: 5
    - lines_out:
      - L79
      sources_out:
      - S8
      min_fault_a: 587.4202791980508
      sGroup: 5
    - lines_out:
      - L24
      sources_out:
      - S3
      min_fault_a: 586.8861064342102
      sGroup: 5
    - lines_out:
      - L49
      sources_out: []
      min_fault_a: 582.1720426560489
      sGroup: 5
    - lines_out:
      - L1314
      sources_out:
      - S1
      min_fault_a: 582.1529198261687
      sGroup: 5
    - lines_out:
      - L1314
      sources_out:
      - S2
      min_fault_a: 578.85645670508
      sGroup: 5
    - lines_out:
      - L79
      sources_out:
      - S3
      min_fault_a: 578.2480933146936
      sGroup: 5
    - lines_out:
      - L78
      sources_out:
      - S1
      min_fault_a: 577.5085648993944
      sGroup: 5
    - lines_out:
      - L914
      sources_out:
      - S2
      min_fault_a: 575.0090364919006
      sGroup: 5
    - lines_out:
      - L914
      sources_out:
      - S1
      min_fault_a: 571.5493042099818
      sGroup: 5
    - lines_out:
      - L49
      sources_out:
      - S2
      min_fault_a: 571.3440904942611
      sGroup: 5
    - lines_out:
      - L49
      sources_out:
      - S3
      min_fault_a: 557.2452306080224
      sGroup: 5
    - lines_out:
      - L1314
      sources_out:
      - S3
      min_fault_a: 526.9348058730303
      sGroup: 6
    - lines_out:
      - L914
      sources_out:
      - S3
      min_fault_a: 516.5843038388339
      sGroup: 6
  R914:
    relay: R914
    width_a: 105.0
    groups:
    - sGroup: 1
      lower_a: 951.1947619820119
      upper_a: 1056.1947619820119
      StrVal: 475.59738099100593
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 2
      lower_a: 846.1947619820119
      upper_a: 951.1947619820119
      StrVal: 423.09738099100593
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 3
      lower_a: 741.1947619820119
      upper_a: 846.1947619820119
      StrVal: 370.59738099100593
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 4
      lower_a: 636.1947619820119
      upper_a: 741.1947619820119
      StrVal: 368.7695991532994
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 5
      lower_a: 531.1947619820119
      upper_a: 636.1947619820119
      StrVal: 368.7695991532994
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 6
      lower_a: 426.19476198201187
      upper_a: 531.1947619820119
      StrVal: 368.7695991532994
      TmMult: 0.025
      curve: standard inverse/IEC
    selection:
    - lines_out:
      - L1314
      sources_out:
      - S8
      min_fault_a: 1056.1947619820119
      sGroup: 1
    - lines_out:
      - L1314
      sources_out: []
      min_fault_a: 970.622710936086
      sGroup: 1
    - lines_out:
      - L1314
      sources_out:
      - S2
      min_fault_a: 927.9792775922144
      sGroup: 2
    - lines_out:
      - L1314
      sources_out:
      - S1
      min_fault_a: 925.9161107061865
      sGroup: 2
    - lines_out:
      - L1314
      sources_out:
      - S6
      min_fault_a: 894.8368805046026
      sGroup: 2
    - lines_out:
      - L1314
      sources_out:
      - S3
      min_fault_a: 889.1581084199737
      sGroup: 2
    - lines_out:
      - L56
      sources_out:
      - S6
      min_fault_a: 777.7925324564817
      sGroup: 3
    - lines_out:
      - L613
      sources_out:
      - S8
      min_fault_a: 769.8068208957006
      sGroup: 3
    - lines_out:
      - L613
      sources_out:
      - S6
      min_fault_a: 766.8680425239895
      sGroup: 3
    - lines_out:
      - L78
      sources_out:
      - S6
      min_fault_a: 765.7410055905859
      sGroup: 3
    - lines_out:
      - L56
      sources_out:
      - S8
      min_fault_a: 762.9938362474833
      sGroup: 3
    - lines_out:
      - L25
      sources_out:
      - S6
      min_fault_a: 721.7746532810377
      sGroup: 4
    - lines_out:
      - L612
      sources_out:
      - S6
      min_fault_a: 720.1444801382364
      sGroup: 4
    - lines_out:
      - L613
      sources_out:
      - S1
      min_fault_a: 717.8718630773592
      sGroup: 4
    - lines_out:
      - L1213
      sources_out:
      - S6
      min_fault_a: 715.91290501332
      sGroup: 4
    - lines_out:
      - L47
      sources_out:
      - S6
      min_fault_a: 713.2252337099005
      sGroup: 4
    - lines_out:
      - L612
      sources_out:
      - S8
      min_fault_a: 708.190211103467
      sGroup: 4
    - lines_out:
      - L613
      sources_out: []
      min_fault_a: 706.0653617453817
      sGroup: 4
    - lines_out:
      - L25
      sources_out:
      - S8
      min_fault_a: 697.999212754312
      sGroup: 4
    - lines_out: []
      sources_out:
      - S6
      min_fault_a: 697.6616203230836
      sGroup: 4
    - lines_out:
      - L23
      sources_out:
      - S6
      min_fault_a: 696.7126711118846
      sGroup: 4
    - lines_out:
      - L79
      sources_out:
      - S6
      min_fault_a: 696.130673580955
      sGroup: 4
    - lines_out:
      - L1213
      sources_out:
      - S8
      min_fault_a: 693.5561282422955
      sGroup: 4
    - lines_out:
      - L611
      sources_out:
      - S6
      min_fault_a: 690.9042811813044
      sGroup: 4
    - lines_out:
      - L56
      sources_out: []
      min_fault_a: 690.2544201616673
      sGroup: 4
    - lines_out:
      - L1011
      sources_out:
      - S6
      min_fault_a: 689.1831825035116
      sGroup: 4
    - lines_out:
      - L910
      sources_out:
      - S6
      min_fault_a: 688.234470782563
      sGroup: 4
    - lines_out:
      - L613
      sources_out:
      - S2
      min_fault_a: 682.2444937476822
      sGroup: 4
    - lines_out:
      - L612
      sources_out:
      - S1
      min_fault_a: 671.1042478303704
      sGroup: 4
    - lines_out: []
      sources_out:
      - S8
      min_fault_a: 668.8339219100309
      sGroup: 4
    - lines_out:
      - L78
      sources_out: []
      min_fault_a: 668.8339080727598
      sGroup: 4
    - lines_out:
      - L78
      sources_out:
      - S8
      min_fault_a: 668.8339080727565
      sGroup: 4
    - lines_out:
      - L23
      sources_out:
      - S8
      min_fault_a: 668.2327002644358
      sGroup: 4
    - lines_out:
      - L613
      sources_out:
      - S3
      min_fault_a: 664.9028520715291
      sGroup: 4
    - lines_out:
      - L611
      sources_out:
      - S8
      min_fault_a: 659.8323868427339
      sGroup: 4
    - lines_out:
      - L1011
      sources_out:
      - S8
      min_fault_a: 658.1272617680124
      sGroup: 4
    - lines_out:
      - L45
      sources_out:
      - S6
      min_fault_a: 655.1481586808628
      sGroup: 4
    - lines_out:
      - L910
      sources_out:
      - S8
      min_fault_a: 655.0815442190373
      sGroup: 4
    - lines_out:
      - L47
      sources_out: []
      min_fault_a: 654.1883899483174
      sGroup: 4
    - lines_out:
      - L56
      sources_out:
      - S2
      min_fault_a: 653.5957388731057
      sGroup: 4
    - lines_out:
      - L612
      sources_out: []
      min_fault_a: 653.4246672313152
      sGroup: 4
    - lines_out:
      - L1213
      sources_out:
      - S1
      min_fault_a: 653.1490778433587
      sGroup: 4
    - lines_out:
      - L25
      sources_out: []
      min_fault_a: 643.8310054911798
      sGroup: 4
    - lines_out:
      - L78
      sources_out:
      - S2
      min_fault_a: 642.5776871646594
      sGroup: 4
    - lines_out:
      - L56
      sources_out:
      - S1
      min_fault_a: 641.8035004886603
      sGroup: 4
    - lines_out:
      - L25
      sources_out:
      - S1
      min_fault_a: 640.636691731758
      sGroup: 4
    - lines_out:
      - L23
      sources_out:
      - S1
      min_fault_a: 639.2454817847204
      sGroup: 4
    - lines_out:
      - L34
      sources_out:
      - S6
      min_fault_a: 638.7669651329513
      sGroup: 4
    - lines_out:
      - L12
      sources_out:
      - S6
      min_fault_a: 638.4209820378717
      sGroup: 4
    - lines_out:
      - L1213
      sources_out: []
      min_fault_a: 638.2247671408319
      sGroup: 4
    - lines_out:
      - L47
      sources_out:
      - S1
      min_fault_a: 638.1483107578216
      sGroup: 4
    - lines_out:
      - L12
      sources_out:
      - S1
      min_fault_a: 637.7113852569292
      sGroup: 4
    - lines_out:
      - L15
      sources_out:
      - S1
      min_fault_a: 637.7043932725873
      sGroup: 4
    - lines_out: []
      sources_out:
      - S1
      min_fault_a: 636.1960746279398
      sGroup: 4
    - lines_out:
      - L612
      sources_out:
      - S2
      min_fault_a: 634.6642437742473
      sGroup: 5
    - lines_out:
      - L12
      sources_out:
      - S8
      min_fault_a: 632.1104922149236
      sGroup: 5
    - lines_out:
      - L15
      sources_out:
      - S6
      min_fault_a: 631.9760622165505
      sGroup: 5
    - lines_out:
      - L47
      sources_out:
      - S2
      min_fault_a: 631.9477642681503
      sGroup: 5
    - lines_out:
      - L45
      sources_out:
      - S1
      min_fault_a: 629.9713976337231
      sGroup: 5
    - lines_out:
      - L12
      sources_out: []
      min_fault_a: 629.7288685010539
      sGroup: 5
    - lines_out:
      - L24
      sources_out:
      - S6
      min_fault_a: 628.8870417579944
      sGroup: 5
    - lines_out:
      - L23
      sources_out: []
      min_fault_a: 628.2513854204047
      sGroup: 5
    - lines_out:
      - L45
      sources_out:
      - S8
      min_fault_a: 627.6608539041811
      sGroup: 5
    - lines_out:
      - L49
      sources_out:
      - S6
      min_fault_a: 626.4239943129941
      sGroup: 5
    - lines_out: []
      sources_out: []
      min_fault_a: 623.0212531083772
      sGroup: 5
    - lines_out:
      - L15
      sources_out: []
      min_fault_a: 621.0190753775412
      sGroup: 5
    - lines_out:
      - L1213
      sources_out:
      - S2
      min_fault_a: 619.3361613521457
      sGroup: 5
    - lines_out:
      - L612
      sources_out:
      - S3
      min_fault_a: 618.8152187840268
      sGroup: 5
    - lines_out:
      - L45
      sources_out: []
      min_fault_a: 617.3977382404146
      sGroup: 5
    - lines_out:
      - L23
      sources_out:
      - S2
      min_fault_a: 615.8100872067145
      sGroup: 5
    - lines_out:
      - L47
      sources_out:
      - S3
      min_fault_a: 614.6834001550052
      sGroup: 5
    - lines_out:
      - L24
      sources_out:
      - S1
      min_fault_a: 612.4212385115591
      sGroup: 5
    - lines_out:
      - L79
      sources_out: []
      min_fault_a: 608.6005740526548
      sGroup: 5
    - lines_out:
      - L56
      sources_out:
      - S3
      min_fault_a: 606.6592142311209
      sGroup: 5
    - lines_out:
      - L34
      sources_out:
      - S1
      min_fault_a: 606.4085890001639
      sGroup: 5
    - lines_out:
      - L1213
      sources_out:
      - S3
      min_fault_a: 604.9392786830343
      sGroup: 5
    - lines_out:
      - L25
      sources_out:
      - S2
      min_fault_a: 604.1425317687127
      sGroup: 5
    - lines_out: []
      sources_out:
      - S2
      min_fault_a: 602.716470156957
      sGroup: 5
    - lines_out:
      - L15
      sources_out:
      - S8
      min_fault_a: 602.5106366407108
      sGroup: 5
    - lines_out:
      - L24
      sources_out:
      - S8
      min_fault_a: 602.1920341225608
      sGroup: 5
    - lines_out:
      - L34
      sources_out:
      - S8
      min_fault_a: 602.086977931259
      sGroup: 5
    - lines_out:
      - L49
      sources_out:
      - S8
      min_fault_a: 601.8874543012021
      sGroup: 5
    - lines_out:
      - L47
      sources_out:
      - S8
      min_fault_a: 599.3877232356888
      sGroup: 5
    - lines_out:
      - L15
      sources_out:
      - S2
      min_fault_a: 598.9668788351964
      sGroup: 5
    - lines_out:
      - L24
      sources_out: []
      min_fault_a: 598.7626226540501
      sGroup: 5
    - lines_out:
      - L611
      sources_out: []
      min_fault_a: 597.2120348794724
      sGroup: 5
    - lines_out:
      - L34
      sources_out: []
      min_fault_a: 593.732549978389
      sGroup: 5
    - lines_out:
      - L1011
      sources_out: []
      min_fault_a: 593.5094813204154
      sGroup: 5
    - lines_out:
      - L45
      sources_out:
      - S2
      min_fault_a: 593.295876911251
      sGroup: 5
    - lines_out:
      - L12
      sources_out:
      - S2
      min_fault_a: 592.4821758812808
      sGroup: 5
    - lines_out:
      - L25
      sources_out:
      - S3
      min_fault_a: 590.1412683851341
      sGroup: 5
    - lines_out:
      - L79
      sources_out:
      - S2
      min_fault_a: 589.1590167566396
      sGroup: 5
    - lines_out: []
      sources_out:
      - S3
      min_fault_a: 587.9678627864959
      sGroup: 5
    - lines_out:
      - L910
      sources_out: []
      min_fault_a: 585.9701719039023
      sGroup: 5
    - lines_out:
      - L24
      sources_out:
      - S2
      min_fault_a: 584.8795721223682
      sGroup: 5
    - lines_out:
      - L611
      sources_out:
      - S1
      min_fault_a: 582.4795662529908
      sGroup: 5
    - lines_out:
      - L15
      sources_out:
      - S3
      min_fault_a: 580.0580433087571
      sGroup: 5
    - lines_out:
      - L1011
      sources_out:
      - S1
      min_fault_a: 577.8566538529667
      sGroup: 5
    - lines_out:
      - L23
      sources_out:
      - S3
      min_fault_a: 575.7736944126318
      sGroup: 5
    - lines_out:
      - L34
      sources_out:
      - S2
      min_fault_a: 575.3567118027859
      sGroup: 5
    - lines_out:
      - L34
      sources_out:
      - S3
      min_fault_a: 574.4640866815643
      sGroup: 5
    - lines_out:
      - L12
      sources_out:
      - S3
      min_fault_a: 572.1045586086777
      sGroup: 5
    - lines_out:
      - L49
      sources_out:
      - S1
      min_fault_a: 571.3908068865144
      sGroup: 5
    - lines_out:
      - L611
      sources_out:
      - S2
      min_fault_a: 568.6750048312521
      sGroup: 5
    - lines_out:
      - L78
      sources_out:
      - S3
      min_fault_a: 567.9680291154165
      sGroup: 5
    - lines_out:
      - L45
      sources_out:
      - S3
      min_fault_a: 566.3908427982188
      sGroup: 5
    - lines_out:
      - L1011
      sources_out:
      - S2
      min_fault_a: 565.150525538836
      sGroup: 5
    - lines_out:
      - L910
      sources_out:
      - S1
      min_fault_a: 564.7851121416345
      sGroup: 5
    - lines_out:
      - L79
      sources_out:
      - S1
      min_fault_a: 564.474727539698
      sGroup: 5
    - lines_out:
      - L79
      sources_out:
      - S8
      min_fault_a: 563.8829133129065
      sGroup: 5
    - lines_out:
      - L24
      sources_out:
      - S3
      min_fault_a: 561.2427900499424
      sGroup: 5
    - lines_out:
      - L910
      sources_out:
      - S2
      min_fault_a: 559.1907413506289
      sGroup: 5
    - lines_out:
      - L49
      sources_out: []
      min_fault_a: 556.6093672491238
      sGroup: 5
    - lines_out:
      - L79
      sources_out:
      - S3
      min_fault_a: 554.5685938288987
      sGroup: 5
    - lines_out:
      - L78
      sources_out:
      - S1
      min_fault_a: 549.4758938051843
      sGroup: 5
    - lines_out:
      - L49
      sources_out:
      - S2
      min_fault_a: 542.9306755492678
      sGroup: 5
    - lines_out:
      - L49
      sources_out:
      - S3
      min_fault_a: 530.7360817565537
      sGroup: 6
    - lines_out:
      - L611
      sources_out:
      - S3
      min_fault_a: 522.574007563112
      sGroup: 6
    - lines_out:
      - L1011
      sources_out:
      - S3
      min_fault_a: 522.1867761515157
      sGroup: 6
    - lines_out:
      - L910
      sources_out:
      - S3
      min_fault_a: 508.65136006629075
      sGroup: 6
  R94:
    relay: R94
    width_a: 47.216398356184634
    groups:
    - sGroup: 1
      lower_a: 472.1639835618463
      upper_a: 519.3803819180309
      StrVal: 472.1639835618463
      TmMult: 0.025
      curve: standard inverse/IEC
    selection: []
  R97:
    relay: R97
    width_a: 80.0
    groups:
    - sGroup: 1
      lower_a: 730.8695123950079
      upper_a: 810.8695123950079
      StrVal: 557.2475870473379
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 2
      lower_a: 650.8695123950079
      upper_a: 730.8695123950079
      StrVal: 557.2475870473379
      TmMult: 0.025
      curve: standard inverse/IEC
    selection:
    - lines_out:
      - L47
      sources_out:
      - S8
      min_fault_a: 810.8695123950079
      sGroup: 1
    - lines_out:
      - L47
      sources_out:
      - S6
      min_fault_a: 779.1777448041142
      sGroup: 1
    - lines_out:
      - L47
      sources_out: []
      min_fault_a: 716.1506695886274
      sGroup: 2
    - lines_out:
      - L47
      sources_out:
      - S1
      min_fault_a: 702.175872272255
      sGroup: 2
    - lines_out:
      - L47
      sources_out:
      - S2
      min_fault_a: 689.2161782598686
      sGroup: 2
    - lines_out:
      - L47
      sources_out:
      - S3
      min_fault_a: 673.4783394750423
      sGroup: 2
