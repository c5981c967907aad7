# Setting groups and selection maps per relay, written by `ied settings derive`
# from the grid model; the sGroup values stand in the SCD as well.
relays:
  R1011:
    relay: R1011
    width_a: 90.0
    groups:
    - sGroup: 1
      lower_a: 816.5884366431226
      upper_a: 906.5884366431226
      StrVal: 408.2942183215613
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 2
      lower_a: 546.5884366431226
      upper_a: 636.5884366431226
      StrVal: 273.2942183215613
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 3
      lower_a: 456.5884366431226
      upper_a: 546.5884366431226
      StrVal: 228.2942183215613
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 4
      lower_a: 366.5884366431226
      upper_a: 456.5884366431226
      StrVal: 205.22033460935697
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 5
      lower_a: 276.5884366431226
      upper_a: 366.5884366431226
      StrVal: 205.22033460935697
      TmMult: 0.025
      curve: standard inverse/IEC
    selection:
    - lines_out:
      - L611
      sources_out:
      - S1
      min_fault_a: 906.5884366431226
      sGroup: 1
    - lines_out:
      - L611
      sources_out: []
      min_fault_a: 900.1553972603562
      sGroup: 1
    - lines_out:
      - L611
      sources_out:
      - S2
      min_fault_a: 885.3987527054298
      sGroup: 1
    - lines_out:
      - L611
      sources_out:
      - S3
      min_fault_a: 872.7545159294747
      sGroup: 1
    - lines_out:
      - L611
      sources_out:
      - S8
      min_fault_a: 856.8852330159107
      sGroup: 1
    - lines_out:
      - L611
      sources_out:
      - S6
      min_fault_a: 845.3444546395225
      sGroup: 1
    - lines_out:
      - L914
      sources_out:
      - S6
      min_fault_a: 570.4533532571711
      sGroup: 2
    - lines_out:
      - L1314
      sources_out:
      - S6
      min_fault_a: 559.3376726715164
      sGroup: 2
    - lines_out:
      - L56
      sources_out:
      - S6
      min_fault_a: 547.5104693862626
      sGroup: 2
    - lines_out:
      - L78
      sources_out:
      - S6
      min_fault_a: 518.1755974370413
      sGroup: 3
    - lines_out:
      - L914
      sources_out:
      - S8
      min_fault_a: 505.4565003495728
      sGroup: 3
    - lines_out:
      - L1314
      sources_out:
      - S8
      min_fault_a: 497.552647779894
      sGroup: 3
    - lines_out:
      - L613
      sources_out:
      - S6
      min_fault_a: 491.3444004369436
      sGroup: 3
    - lines_out:
      - L56
      sources_out:
      - S8
      min_fault_a: 489.85703799951193
      sGroup: 3
    - lines_out:
      - L25
      sources_out:
      - S6
      min_fault_a: 489.0878586998411
      sGroup: 3
    - lines_out:
      - L914
      sources_out:
      - S1
      min_fault_a: 484.49100301933703
      sGroup: 3
    - lines_out:
      - L914
      sources_out: []
      min_fault_a: 482.6821811821901
      sGroup: 3
    - lines_out:
      - L1213
      sources_out:
      - S6
      min_fault_a: 481.51797861970516
      sGroup: 3
    - lines_out:
      - L612
      sources_out:
      - S6
      min_fault_a: 480.60440338193837
      sGroup: 3
    - lines_out:
      - L23
      sources_out:
      - S6
      min_fault_a: 478.7359916931783
      sGroup: 3
    - lines_out:
      - L47
      sources_out:
      - S6
      min_fault_a: 477.39734849609346
      sGroup: 3
    - lines_out:
      - L1314
      sources_out: []
      min_fault_a: 477.3726581144327
      sGroup: 3
    - lines_out: []
      sources_out:
      - S6
      min_fault_a: 476.1560308657621
      sGroup: 3
    - lines_out:
      - L1314
      sources_out:
      - S1
      min_fault_a: 474.95654311057206
      sGroup: 3
    - lines_out:
      - L79
      sources_out:
      - S6
      min_fault_a: 470.6000288335894
      sGroup: 3
    - lines_out:
      - L45
      sources_out:
      - S6
      min_fault_a: 462.1638533047712
      sGroup: 3
    - lines_out:
      - L914
      sources_out:
      - S2
      min_fault_a: 452.47073093304454
      sGroup: 4
    - lines_out:
      - L56
      sources_out:
      - S1
      min_fault_a: 451.7557104913607
      sGroup: 4
    - lines_out:
      - L56
      sources_out: []
      min_fault_a: 446.97685405064954
      sGroup: 4
    - lines_out:
      - L12
      sources_out:
      - S6
      min_fault_a: 445.5449985449124
      sGroup: 4
    - lines_out:
      - L613
      sources_out:
      - S8
      min_fault_a: 444.1370325596604
      sGroup: 4
    - lines_out:
      - L15
      sources_out:
      - S6
      min_fault_a: 443.5226507590619
      sGroup: 4
    - lines_out:
      - L1314
      sources_out:
      - S2
      min_fault_a: 443.30643404565035
      sGroup: 4
    - lines_out:
      - L613
      sources_out:
      - S1
      min_fault_a: 442.04722962623345
      sGroup: 4
    - lines_out:
      - L25
      sources_out:
      - S8
      min_fault_a: 440.5755006269135
      sGroup: 4
    - lines_out:
      - L45
      sources_out:
      - S1
      min_fault_a: 440.0884031266767
      sGroup: 4
    - lines_out:
      - L613
      sources_out: []
      min_fault_a: 437.46403205461826
      sGroup: 4
    - lines_out:
      - L47
      sources_out: []
      min_fault_a: 434.31642960021355
      sGroup: 4
    - lines_out:
      - L1213
      sources_out:
      - S1
      min_fault_a: 433.69254705530415
      sGroup: 4
    - lines_out:
      - L914
      sources_out:
      - S3
      min_fault_a: 433.3980075117454
      sGroup: 4
    - lines_out:
      - L1213
      sources_out:
      - S8
      min_fault_a: 432.80723785389785
      sGroup: 4
    - lines_out:
      - L23
      sources_out:
      - S1
      min_fault_a: 432.80321731871
      sGroup: 4
    - lines_out:
      - L25
      sources_out:
      - S1
      min_fault_a: 432.2273807361807
      sGroup: 4
    - lines_out:
      - L45
      sources_out: []
      min_fault_a: 431.7846224759673
      sGroup: 4
    - lines_out:
      - L24
      sources_out:
      - S6
      min_fault_a: 430.907625645315
      sGroup: 4
    - lines_out:
      - L12
      sources_out:
      - S1
      min_fault_a: 430.6757730255728
      sGroup: 4
    - lines_out:
      - L15
      sources_out:
      - S1
      min_fault_a: 430.67249806234975
      sGroup: 4
    - lines_out: []
      sources_out:
      - S1
      min_fault_a: 430.1520520476691
      sGroup: 4
    - lines_out:
      - L612
      sources_out:
      - S8
      min_fault_a: 429.7694303545497
      sGroup: 4
    - lines_out:
      - L612
      sources_out:
      - S1
      min_fault_a: 429.59250060929736
      sGroup: 4
    - lines_out:
      - L34
      sources_out:
      - S6
      min_fault_a: 429.445898126326
      sGroup: 4
    - lines_out:
      - L12
      sources_out: []
      min_fault_a: 428.88122724504143
      sGroup: 4
    - lines_out:
      - L56
      sources_out:
      - S2
      min_fault_a: 428.51967391296023
      sGroup: 4
    - lines_out:
      - L23
      sources_out: []
      min_fault_a: 427.62178189678826
      sGroup: 4
    - lines_out:
      - L1213
      sources_out: []
      min_fault_a: 426.8293144708513
      sGroup: 4
    - lines_out:
      - L23
      sources_out:
      - S8
      min_fault_a: 426.6977711193356
      sGroup: 4
    - lines_out: []
      sources_out:
      - S8
      min_fault_a: 426.1731596035753
      sGroup: 4
    - lines_out:
      - L78
      sources_out: []
      min_fault_a: 426.17314274521016
      sGroup: 4
    - lines_out:
      - L78
      sources_out:
      - S8
      min_fault_a: 426.1731427452084
      sGroup: 4
    - lines_out:
      - L25
      sources_out: []
      min_fault_a: 425.8240832335869
      sGroup: 4
    - lines_out:
      - L47
      sources_out:
      - S1
      min_fault_a: 425.71002967880275
      sGroup: 4
    - lines_out:
      - L1314
      sources_out:
      - S3
      min_fault_a: 424.2322355860224
      sGroup: 4
    - lines_out:
      - L612
      sources_out: []
      min_fault_a: 423.35579403006005
      sGroup: 4
    - lines_out: []
      sources_out: []
      min_fault_a: 423.30896335297075
      sGroup: 4
    - lines_out:
      - L47
      sources_out:
      - S2
      min_fault_a: 420.356226120167
      sGroup: 4
    - lines_out:
      - L613
      sources_out:
      - S2
      min_fault_a: 417.9680323031289
      sGroup: 4
    - lines_out:
      - L49
      sources_out:
      - S6
      min_fault_a: 417.7923371290781
      sGroup: 4
    - lines_out:
      - L15
      sources_out: []
      min_fault_a: 417.30196716562233
      sGroup: 4
    - lines_out:
      - L56
      sources_out:
      - S3
      min_fault_a: 415.6194965332289
      sGroup: 4
    - lines_out:
      - L24
      sources_out:
      - S1
      min_fault_a: 413.5008545791832
      sGroup: 4
    - lines_out:
      - L45
      sources_out:
      - S8
      min_fault_a: 412.78308338940195
      sGroup: 4
    - lines_out:
      - L45
      sources_out:
      - S2
      min_fault_a: 411.7790867815297
      sGroup: 4
    - lines_out:
      - L23
      sources_out:
      - S2
      min_fault_a: 411.7071508357307
      sGroup: 4
    - lines_out:
      - L1213
      sources_out:
      - S2
      min_fault_a: 410.14358853071343
      sGroup: 4
    - lines_out:
      - L25
      sources_out:
      - S2
      min_fault_a: 409.10375243899335
      sGroup: 4
    - lines_out: []
      sources_out:
      - S2
      min_fault_a: 407.0415913352173
      sGroup: 4
    - lines_out:
      - L612
      sources_out:
      - S2
      min_fault_a: 406.1757580905214
      sGroup: 4
    - lines_out:
      - L34
      sources_out:
      - S1
      min_fault_a: 405.38853915733137
      sGroup: 4
    - lines_out:
      - L47
      sources_out:
      - S3
      min_fault_a: 405.2008352739902
      sGroup: 4
    - lines_out:
      - L12
      sources_out:
      - S8
      min_fault_a: 404.8753652351383
      sGroup: 4
    - lines_out:
      - L24
      sources_out: []
      min_fault_a: 404.5246364809393
      sGroup: 4
    - lines_out:
      - L613
      sources_out:
      - S3
      min_fault_a: 404.00613449709914
      sGroup: 4
    - lines_out:
      - L78
      sources_out:
      - S2
      min_fault_a: 401.28435504081926
      sGroup: 4
    - lines_out:
      - L15
      sources_out:
      - S2
      min_fault_a: 399.60271883702205
      sGroup: 4
    - lines_out:
      - L34
      sources_out: []
      min_fault_a: 398.6778755520053
      sGroup: 4
    - lines_out:
      - L1213
      sources_out:
      - S3
      min_fault_a: 397.5328776299311
      sGroup: 4
    - lines_out:
      - L12
      sources_out:
      - S2
      min_fault_a: 397.1279355380942
      sGroup: 4
    - lines_out:
      - L24
      sources_out:
      - S2
      min_fault_a: 396.58305068567034
      sGroup: 4
    - lines_out:
      - L25
      sources_out:
      - S3
      min_fault_a: 395.89122337251126
      sGroup: 4
    - lines_out: []
      sources_out:
      - S3
      min_fault_a: 395.4135160461882
      sGroup: 4
    - lines_out:
      - L79
      sources_out: []
      min_fault_a: 394.6734986108408
      sGroup: 4
    - lines_out:
      - L612
      sources_out:
      - S3
      min_fault_a: 393.5757603144647
      sGroup: 4
    - lines_out:
      - L45
      sources_out:
      - S3
      min_fault_a: 391.86943027968067
      sGroup: 4
    - lines_out:
      - L47
      sources_out:
      - S8
      min_fault_a: 388.9942423323416
      sGroup: 4
    - lines_out:
      - L23
      sources_out:
      - S3
      min_fault_a: 387.740568577271
      sGroup: 4
    - lines_out:
      - L15
      sources_out:
      - S3
      min_fault_a: 387.715321325829
      sGroup: 4
    - lines_out:
      - L49
      sources_out:
      - S1
      min_fault_a: 386.8855259428414
      sGroup: 4
    - lines_out:
      - L34
      sources_out:
      - S3
      min_fault_a: 386.37384599443715
      sGroup: 4
    - lines_out:
      - L15
      sources_out:
      - S8
      min_fault_a: 385.8654253464906
      sGroup: 4
    - lines_out:
      - L12
      sources_out:
      - S3
      min_fault_a: 384.379964012299
      sGroup: 4
    - lines_out:
      - L34
      sources_out:
      - S2
      min_fault_a: 384.2587041019113
      sGroup: 4
    - lines_out:
      - L79
      sources_out:
      - S2
      min_fault_a: 380.5909636057531
      sGroup: 4
    - lines_out:
      - L49
      sources_out: []
      min_fault_a: 378.2512543386034
      sGroup: 4
    - lines_out:
      - L24
      sources_out:
      - S8
      min_fault_a: 376.69084567242345
      sGroup: 4
    - lines_out:
      - L24
      sources_out:
      - S3
      min_fault_a: 374.8709713569757
      sGroup: 4
    - lines_out:
      - L49
      sources_out:
      - S8
      min_fault_a: 372.9216702336847
      sGroup: 4
    - lines_out:
      - L34
      sources_out:
      - S8
      min_fault_a: 369.861756594651
      sGroup: 4
    - lines_out:
      - L79
      sources_out:
      - S1
      min_fault_a: 369.15760374991476
      sGroup: 4
    - lines_out:
      - L49
      sources_out:
      - S2
      min_fault_a: 366.26638970141363
      sGroup: 5
    - lines_out:
      - L79
      sources_out:
      - S8
      min_fault_a: 365.6600825721059
      sGroup: 5
    - lines_out:
      - L79
      sources_out:
      - S3
      min_fault_a: 361.4290661503878
      sGroup: 5
    - lines_out:
      - L78
      sources_out:
      - S1
      min_fault_a: 359.9168774129151
      sGroup: 5
    - lines_out:
      - L78
      sources_out:
      - S3
      min_fault_a: 359.788772914322
      sGroup: 5
    - lines_out:
      - L49
      sources_out:
      - S3
      min_fault_a: 356.68053019428226
      sGroup: 5
  R109:
    relay: R109
    width_a: 40.0
    groups:
    - sGroup: 1
      lower_a: 397.6010783888602
      upper_a: 437.6010783888602
      StrVal: 368.2129977637235
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 2
      lower_a: 357.6010783888602
      upper_a: 397.6010783888602
      StrVal: 357.6010783888602
      TmMult: 0.025
      curve: standard inverse/IEC
    selection:
    - lines_out:
      - L1314
      sources_out:
      - S8
      min_fault_a: 437.6010783888602
      sGroup: 1
    - lines_out:
      - L1314
      sources_out:
      - S3
      min_fault_a: 432.61531844308706
      sGroup: 1
    - lines_out:
      - L1314
      sources_out:
      - S1
      min_fault_a: 423.86252953986127
      sGroup: 1
    - lines_out:
      - L1314
      sources_out: []
      min_fault_a: 419.30913496098736
      sGroup: 1
    - lines_out:
      - L1314
      sources_out:
      - S2
      min_fault_a: 419.1974471510496
      sGroup: 1
    - lines_out:
      - L914
      sources_out:
      - S8
      min_fault_a: 408.65575345665565
      sGroup: 1
    - lines_out:
      - L914
      sources_out:
      - S3
      min_fault_a: 402.3073209723914
      sGroup: 1
    - lines_out:
      - L914
      sources_out:
      - S1
      min_fault_a: 393.21889654899735
      sGroup: 2
    - lines_out:
      - L914
      sources_out: []
      min_fault_a: 390.48636944575924
      sGroup: 2
    - lines_out:
      - L914
      sources_out:
      - S2
      min_fault_a: 388.0662828042963
      sGroup: 2
  R1110:
    relay: R1110
    width_a: 75.0
    groups:
    - sGroup: 1
      lower_a: 685.5294681633542
      upper_a: 760.5294681633542
      StrVal: 342.7647340816771
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 2
      lower_a: 535.5294681633542
      upper_a: 610.5294681633542
      StrVal: 267.7647340816771
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 3
      lower_a: 460.5294681633542
      upper_a: 535.5294681633542
      StrVal: 230.2647340816771
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 4
      lower_a: 385.5294681633542
      upper_a: 460.5294681633542
      StrVal: 205.22033460935697
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 5
      lower_a: 310.5294681633542
      upper_a: 385.5294681633542
      StrVal: 205.22033460935697
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 6
      lower_a: 235.52946816335418
      upper_a: 310.5294681633542
      StrVal: 205.22033460935697
      TmMult: 0.025
      curve: standard inverse/IEC
    selection:
    - lines_out:
      - L910
      sources_out:
      - S6
      min_fault_a: 760.5294681633542
      sGroup: 1
    - lines_out:
      - L910
      sources_out: []
      min_fault_a: 597.429435784199
      sGroup: 2
    - lines_out:
      - L910
      sources_out:
      - S1
      min_fault_a: 588.711424359636
      sGroup: 2
    - lines_out:
      - L910
      sources_out:
      - S2
      min_fault_a: 584.1387792639246
      sGroup: 2
    - lines_out:
      - L910
      sources_out:
      - S8
      min_fault_a: 581.456610843376
      sGroup: 2
    - lines_out:
      - L910
      sources_out:
      - S3
      min_fault_a: 580.8105987854112
      sGroup: 2
    - lines_out:
      - L1314
      sources_out:
      - S8
      min_fault_a: 520.8776673663825
      sGroup: 3
    - lines_out:
      - L1314
      sources_out:
      - S1
      min_fault_a: 516.1174215037908
      sGroup: 3
    - lines_out:
      - L1314
      sources_out:
      - S3
      min_fault_a: 515.1960417576036
      sGroup: 3
    - lines_out:
      - L1314
      sources_out:
      - S2
      min_fault_a: 504.4656532397838
      sGroup: 3
    - lines_out:
      - L1314
      sources_out: []
      min_fault_a: 503.13529653128603
      sGroup: 3
    - lines_out:
      - L914
      sources_out:
      - S8
      min_fault_a: 486.99304257866123
      sGroup: 3
    - lines_out:
      - L914
      sources_out:
      - S1
      min_fault_a: 483.2780111931693
      sGroup: 3
    - lines_out:
      - L914
      sources_out:
      - S3
      min_fault_a: 482.1009037573755
      sGroup: 3
    - lines_out:
      - L613
      sources_out:
      - S8
      min_fault_a: 472.3186247001523
      sGroup: 3
    - lines_out:
      - L613
      sources_out:
      - S1
      min_fault_a: 471.96533461399787
      sGroup: 3
    - lines_out:
      - L914
      sources_out:
      - S2
      min_fault_a: 470.371154935424
      sGroup: 3
    - lines_out:
      - L914
      sources_out: []
      min_fault_a: 470.27526194265175
      sGroup: 3
    - lines_out:
      - L613
      sources_out:
      - S3
      min_fault_a: 468.43927719524976
      sGroup: 3
    - lines_out:
      - L79
      sources_out:
      - S6
      min_fault_a: 466.3272674436809
      sGroup: 3
    - lines_out:
      - L613
      sources_out:
      - S2
      min_fault_a: 461.4086359671625
      sGroup: 3
    - lines_out:
      - L613
      sources_out: []
      min_fault_a: 460.73474106590584
      sGroup: 3
    - lines_out:
      - L79
      sources_out:
      - S1
      min_fault_a: 454.4745336512816
      sGroup: 4
    - lines_out:
      - L47
      sources_out:
      - S8
      min_fault_a: 454.06868139230136
      sGroup: 4
    - lines_out:
      - L612
      sources_out:
      - S1
      min_fault_a: 451.7306649640992
      sGroup: 4
    - lines_out:
      - L34
      sources_out:
      - S8
      min_fault_a: 451.07756335936324
      sGroup: 4
    - lines_out:
      - L612
      sources_out:
      - S8
      min_fault_a: 451.0540277323896
      sGroup: 4
    - lines_out:
      - L34
      sources_out:
      - S1
      min_fault_a: 451.04265058742317
      sGroup: 4
    - lines_out:
      - L24
      sources_out:
      - S1
      min_fault_a: 450.89898162558427
      sGroup: 4
    - lines_out:
      - L78
      sources_out:
      - S3
      min_fault_a: 450.7765993712305
      sGroup: 4
    - lines_out:
      - L49
      sources_out:
      - S1
      min_fault_a: 450.6203625564288
      sGroup: 4
    - lines_out:
      - L1213
      sources_out:
      - S1
      min_fault_a: 450.6082468304929
      sGroup: 4
    - lines_out:
      - L24
      sources_out:
      - S8
      min_fault_a: 450.5750272734758
      sGroup: 4
    - lines_out:
      - L45
      sources_out:
      - S3
      min_fault_a: 449.79878015127633
      sGroup: 4
    - lines_out:
      - L1213
      sources_out:
      - S8
      min_fault_a: 449.7374513841101
      sGroup: 4
    - lines_out:
      - L45
      sources_out:
      - S8
      min_fault_a: 449.73341265189225
      sGroup: 4
    - lines_out:
      - L49
      sources_out:
      - S8
      min_fault_a: 449.58834853029595
      sGroup: 4
    - lines_out:
      - L612
      sources_out:
      - S3
      min_fault_a: 447.39672886889855
      sGroup: 4
    - lines_out:
      - L45
      sources_out:
      - S1
      min_fault_a: 447.21503981693644
      sGroup: 4
    - lines_out:
      - L79
      sources_out:
      - S3
      min_fault_a: 447.04215846673486
      sGroup: 4
    - lines_out:
      - L79
      sources_out:
      - S8
      min_fault_a: 446.9626848418081
      sGroup: 4
    - lines_out: []
      sources_out:
      - S1
      min_fault_a: 446.50347306917837
      sGroup: 4
    - lines_out:
      - L47
      sources_out:
      - S1
      min_fault_a: 446.4047072614846
      sGroup: 4
    - lines_out:
      - L24
      sources_out:
      - S3
      min_fault_a: 446.18179688502624
      sGroup: 4
    - lines_out:
      - L1213
      sources_out:
      - S3
      min_fault_a: 446.0457534484072
      sGroup: 4
    - lines_out:
      - L23
      sources_out:
      - S3
      min_fault_a: 445.87066287128147
      sGroup: 4
    - lines_out:
      - L47
      sources_out:
      - S6
      min_fault_a: 445.8504179239642
      sGroup: 4
    - lines_out:
      - L78
      sources_out:
      - S2
      min_fault_a: 445.33245448589093
      sGroup: 4
    - lines_out:
      - L12
      sources_out:
      - S8
      min_fault_a: 445.217243226883
      sGroup: 4
    - lines_out: []
      sources_out:
      - S8
      min_fault_a: 445.17655610961157
      sGroup: 4
    - lines_out:
      - L78
      sources_out: []
      min_fault_a: 445.1765521595733
      sGroup: 4
    - lines_out:
      - L78
      sources_out:
      - S8
      min_fault_a: 445.1765521595726
      sGroup: 4
    - lines_out:
      - L12
      sources_out:
      - S1
      min_fault_a: 444.30453866185513
      sGroup: 4
    - lines_out:
      - L15
      sources_out:
      - S1
      min_fault_a: 444.30110173323095
      sGroup: 4
    - lines_out:
      - L49
      sources_out:
      - S3
      min_fault_a: 443.42997255004025
      sGroup: 4
    - lines_out:
      - L79
      sources_out: []
      min_fault_a: 443.27525155785514
      sGroup: 4
    - lines_out:
      - L23
      sources_out:
      - S8
      min_fault_a: 443.14537199202493
      sGroup: 4
    - lines_out:
      - L79
      sources_out:
      - S2
      min_fault_a: 443.03737992870913
      sGroup: 4
    - lines_out:
      - L23
      sources_out:
      - S1
      min_fault_a: 442.99611602912
      sGroup: 4
    - lines_out:
      - L12
      sources_out:
      - S3
      min_fault_a: 441.736992454898
      sGroup: 4
    - lines_out:
      - L612
      sources_out:
      - S2
      min_fault_a: 441.659902344797
      sGroup: 4
    - lines_out: []
      sources_out:
      - S3
      min_fault_a: 441.5643139355352
      sGroup: 4
    - lines_out:
      - L56
      sources_out:
      - S1
      min_fault_a: 441.54109514374244
      sGroup: 4
    - lines_out:
      - L612
      sources_out: []
      min_fault_a: 441.3339840813498
      sGroup: 4
    - lines_out:
      - L34
      sources_out: []
      min_fault_a: 441.0494773197847
      sGroup: 4
    - lines_out:
      - L34
      sources_out:
      - S3
      min_fault_a: 440.8007417762516
      sGroup: 4
    - lines_out:
      - L34
      sources_out:
      - S2
      min_fault_a: 440.55541777457864
      sGroup: 4
    - lines_out:
      - L25
      sources_out:
      - S1
      min_fault_a: 440.437904827507
      sGroup: 4
    - lines_out:
      - L1213
      sources_out:
      - S2
      min_fault_a: 440.3526906106979
      sGroup: 4
    - lines_out:
      - L1213
      sources_out: []
      min_fault_a: 440.1636898824119
      sGroup: 4
    - lines_out:
      - L49
      sources_out: []
      min_fault_a: 439.24812390548885
      sGroup: 4
    - lines_out:
      - L24
      sources_out: []
      min_fault_a: 439.03075201392755
      sGroup: 4
    - lines_out:
      - L49
      sources_out:
      - S2
      min_fault_a: 438.7214620297935
      sGroup: 4
    - lines_out:
      - L45
      sources_out:
      - S2
      min_fault_a: 438.5712039901655
      sGroup: 4
    - lines_out:
      - L25
      sources_out:
      - S8
      min_fault_a: 438.4619153053799
      sGroup: 4
    - lines_out:
      - L25
      sources_out:
      - S3
      min_fault_a: 438.43369269587697
      sGroup: 4
    - lines_out:
      - L47
      sources_out:
      - S3
      min_fault_a: 438.1667779537628
      sGroup: 4
    - lines_out:
      - L24
      sources_out:
      - S2
      min_fault_a: 437.81702235243193
      sGroup: 4
    - lines_out:
      - L56
      sources_out: []
      min_fault_a: 436.7246266501176
      sGroup: 4
    - lines_out:
      - L15
      sources_out:
      - S8
      min_fault_a: 436.6800620582402
      sGroup: 4
    - lines_out:
      - L12
      sources_out:
      - S2
      min_fault_a: 436.5650505596421
      sGroup: 4
    - lines_out: []
      sources_out:
      - S2
      min_fault_a: 436.2448838414492
      sGroup: 4
    - lines_out: []
      sources_out: []
      min_fault_a: 436.2087854100776
      sGroup: 4
    - lines_out:
      - L12
      sources_out: []
      min_fault_a: 436.0861217291114
      sGroup: 4
    - lines_out:
      - L47
      sources_out: []
      min_fault_a: 435.4154892405785
      sGroup: 4
    - lines_out:
      - L45
      sources_out: []
      min_fault_a: 435.34621868449005
      sGroup: 4
    - lines_out:
      - L25
      sources_out:
      - S2
      min_fault_a: 434.6525969705537
      sGroup: 4
    - lines_out:
      - L47
      sources_out:
      - S2
      min_fault_a: 434.35616141234806
      sGroup: 4
    - lines_out:
      - L15
      sources_out: []
      min_fault_a: 434.31257934949747
      sGroup: 4
    - lines_out:
      - L56
      sources_out:
      - S2
      min_fault_a: 434.0303082812139
      sGroup: 4
    - lines_out:
      - L23
      sources_out: []
      min_fault_a: 433.41402237030303
      sGroup: 4
    - lines_out:
      - L56
      sources_out:
      - S8
      min_fault_a: 433.3471558433893
      sGroup: 4
    - lines_out:
      - L23
      sources_out:
      - S2
      min_fault_a: 432.72831739289137
      sGroup: 4
    - lines_out:
      - L56
      sources_out:
      - S3
      min_fault_a: 432.0783160703047
      sGroup: 4
    - lines_out:
      - L25
      sources_out: []
      min_fault_a: 429.7476628975526
      sGroup: 4
    - lines_out:
      - L15
      sources_out:
      - S3
      min_fault_a: 427.0111792898802
      sGroup: 4
    - lines_out:
      - L15
      sources_out:
      - S2
      min_fault_a: 426.0699675884241
      sGroup: 4
    - lines_out:
      - L78
      sources_out:
      - S1
      min_fault_a: 424.9494399287052
      sGroup: 4
    - lines_out:
      - L78
      sources_out:
      - S6
      min_fault_a: 422.02388030248403
      sGroup: 4
    - lines_out:
      - L45
      sources_out:
      - S6
      min_fault_a: 415.01184808621235
      sGroup: 4
    - lines_out:
      - L1314
      sources_out:
      - S6
      min_fault_a: 410.532750084397
      sGroup: 4
    - lines_out:
      - L49
      sources_out:
      - S6
      min_fault_a: 409.92964291409925
      sGroup: 4
    - lines_out:
      - L24
      sources_out:
      - S6
      min_fault_a: 406.639269424053
      sGroup: 4
    - lines_out:
      - L34
      sources_out:
      - S6
      min_fault_a: 400.7834651581382
      sGroup: 4
    - lines_out:
      - L613
      sources_out:
      - S6
      min_fault_a: 398.56845754775173
      sGroup: 4
    - lines_out:
      - L914
      sources_out:
      - S6
      min_fault_a: 398.5509963691303
      sGroup: 4
    - lines_out:
      - L1213
      sources_out:
      - S6
      min_fault_a: 393.8404071707856
      sGroup: 4
    - lines_out:
      - L612
      sources_out:
      - S6
      min_fault_a: 393.6311241696192
      sGroup: 4
    - lines_out: []
      sources_out:
      - S6
      min_fault_a: 392.52018761529047
      sGroup: 4
    - lines_out:
      - L23
      sources_out:
      - S6
      min_fault_a: 386.64969936183155
      sGroup: 4
    - lines_out:
      - L25
      sources_out:
      - S6
      min_fault_a: 382.45377334513535
      sGroup: 5
    - lines_out:
      - L12
      sources_out:
      - S6
      min_fault_a: 375.96441623387153
      sGroup: 5
    - lines_out:
      - L15
      sources_out:
      - S6
      min_fault_a: 309.469454994958
      sGroup: 6
  R116:
    relay: R116
    width_a: 50.0
    groups:
    - sGroup: 1
      lower_a: 470.7224705374624
      upper_a: 520.7224705374624
      StrVal: 355.5926351555362
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 2
      lower_a: 420.7224705374624
      upper_a: 470.7224705374624
      StrVal: 355.5926351555362
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 3
      lower_a: 370.7224705374624
      upper_a: 420.7224705374624
      StrVal: 355.5926351555362
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 4
      lower_a: 320.7224705374624
      upper_a: 370.7224705374624
      StrVal: 320.7224705374624
      TmMult: 0.025
      curve: standard inverse/IEC
    selection:
    - lines_out:
      - L1314
      sources_out:
      - S6
      min_fault_a: 520.7224705374624
      sGroup: 1
    - lines_out:
      - L914
      sources_out:
      - S6
      min_fault_a: 519.5456523264528
      sGroup: 1
    - lines_out:
      - L1314
      sources_out: []
      min_fault_a: 425.7180088286145
      sGroup: 2
    - lines_out:
      - L914
      sources_out: []
      min_fault_a: 423.4199943306207
      sGroup: 2
    - lines_out:
      - L56
      sources_out:
      - S6
      min_fault_a: 379.261803256942
      sGroup: 3
    - lines_out:
      - L1314
      sources_out:
      - S2
      min_fault_a: 374.32041646651913
      sGroup: 3
    - lines_out:
      - L914
      sources_out:
      - S8
      min_fault_a: 365.4675684806437
      sGroup: 4
    - lines_out:
      - L914
      sources_out:
      - S2
      min_fault_a: 363.68953790011614
      sGroup: 4
    - lines_out:
      - L914
      sources_out:
      - S1
      min_fault_a: 355.8222982110959
      sGroup: 4
  R12:
    relay: R12
    width_a: 115.0
    groups:
    - sGroup: 1
      lower_a: 1069.261223830591
      upper_a: 1184.261223830591
      StrVal: 534.6306119152955
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 2
      lower_a: 954.261223830591
      upper_a: 1069.261223830591
      StrVal: 477.1306119152955
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 3
      lower_a: 839.261223830591
      upper_a: 954.261223830591
      StrVal: 452.01674913967054
      TmMult: 0.025
      curve: standard inverse/IEC
    selection:
    - lines_out:
      - L15
      sources_out:
      - S6
      min_fault_a: 1184.261223830591
      sGroup: 1
    - lines_out:
      - L15
      sources_out:
      - S3
      min_fault_a: 1140.7035111847229
      sGroup: 1
    - lines_out:
      - L15
      sources_out:
      - S2
      min_fault_a: 1098.0437270999457
      sGroup: 1
    - lines_out:
      - L78
      sources_out:
      - S3
      min_fault_a: 1061.0606253664628
      sGroup: 2
    - lines_out:
      - L78
      sources_out:
      - S2
      min_fault_a: 1051.501502043355
      sGroup: 2
    - lines_out:
      - L78
      sources_out:
      - S6
      min_fault_a: 1045.943724888301
      sGroup: 2
    - lines_out:
      - L25
      sources_out:
      - S3
      min_fault_a: 1039.5847479630381
      sGroup: 2
    - lines_out:
      - L45
      sources_out:
      - S3
      min_fault_a: 1036.9181915278887
      sGroup: 2
    - lines_out:
      - L15
      sources_out:
      - S8
      min_fault_a: 1033.9059919639112
      sGroup: 2
    - lines_out:
      - L34
      sources_out:
      - S3
      min_fault_a: 1032.173000405934
      sGroup: 2
    - lines_out:
      - L611
      sources_out:
      - S3
      min_fault_a: 1031.2677252453996
      sGroup: 2
    - lines_out:
      - L23
      sources_out:
      - S2
      min_fault_a: 1030.4093111088368
      sGroup: 2
    - lines_out:
      - L1314
      sources_out:
      - S3
      min_fault_a: 1029.6498669697596
      sGroup: 2
    - lines_out:
      - L47
      sources_out:
      - S3
      min_fault_a: 1029.4302055804026
      sGroup: 2
    - lines_out:
      - L1011
      sources_out:
      - S3
      min_fault_a: 1028.867757789046
      sGroup: 2
    - lines_out:
      - L23
      sources_out:
      - S6
      min_fault_a: 1028.3634977717493
      sGroup: 2
    - lines_out:
      - L25
      sources_out:
      - S2
      min_fault_a: 1027.171547339285
      sGroup: 2
    - lines_out:
      - L613
      sources_out:
      - S3
      min_fault_a: 1026.9651071793185
      sGroup: 2
    - lines_out:
      - L612
      sources_out:
      - S3
      min_fault_a: 1025.632108077097
      sGroup: 2
    - lines_out:
      - L914
      sources_out:
      - S3
      min_fault_a: 1025.605327529983
      sGroup: 2
    - lines_out:
      - L1213
      sources_out:
      - S3
      min_fault_a: 1025.4879076402071
      sGroup: 2
    - lines_out: []
      sources_out:
      - S3
      min_fault_a: 1025.1835977491287
      sGroup: 2
    - lines_out:
      - L49
      sources_out:
      - S3
      min_fault_a: 1024.5581669900698
      sGroup: 2
    - lines_out:
      - L56
      sources_out:
      - S6
      min_fault_a: 1024.30589807461
      sGroup: 2
    - lines_out:
      - L910
      sources_out:
      - S3
      min_fault_a: 1024.143238483424
      sGroup: 2
    - lines_out:
      - L24
      sources_out:
      - S3
      min_fault_a: 1023.9158888984923
      sGroup: 2
    - lines_out:
      - L45
      sources_out:
      - S6
      min_fault_a: 1023.8549444731556
      sGroup: 2
    - lines_out:
      - L79
      sources_out:
      - S3
      min_fault_a: 1022.1826532781608
      sGroup: 2
    - lines_out:
      - L23
      sources_out:
      - S3
      min_fault_a: 1020.156282515185
      sGroup: 2
    - lines_out:
      - L56
      sources_out:
      - S3
      min_fault_a: 1018.2294604257119
      sGroup: 2
    - lines_out:
      - L611
      sources_out:
      - S2
      min_fault_a: 1018.1002911419457
      sGroup: 2
    - lines_out:
      - L45
      sources_out:
      - S2
      min_fault_a: 1017.4323357178536
      sGroup: 2
    - lines_out:
      - L24
      sources_out:
      - S2
      min_fault_a: 1017.3735037572112
      sGroup: 2
    - lines_out:
      - L611
      sources_out:
      - S6
      min_fault_a: 1016.390900821257
      sGroup: 2
    - lines_out:
      - L1314
      sources_out:
      - S2
      min_fault_a: 1016.2597826330646
      sGroup: 2
    - lines_out:
      - L1011
      sources_out:
      - S2
      min_fault_a: 1015.6495237536179
      sGroup: 2
    - lines_out:
      - L613
      sources_out:
      - S6
      min_fault_a: 1015.6409736813472
      sGroup: 2
    - lines_out:
      - L612
      sources_out:
      - S6
      min_fault_a: 1015.22032969502
      sGroup: 2
    - lines_out: []
      sources_out:
      - S6
      min_fault_a: 1015.2160349241838
      sGroup: 2
    - lines_out:
      - L1213
      sources_out:
      - S6
      min_fault_a: 1015.1772640671819
      sGroup: 2
    - lines_out:
      - L47
      sources_out:
      - S2
      min_fault_a: 1014.8079016381547
      sGroup: 2
    - lines_out:
      - L1011
      sources_out:
      - S6
      min_fault_a: 1014.6862169239903
      sGroup: 2
    - lines_out:
      - L1314
      sources_out:
      - S6
      min_fault_a: 1014.59113716088
      sGroup: 2
    - lines_out:
      - L613
      sources_out:
      - S2
      min_fault_a: 1014.2421441623299
      sGroup: 2
    - lines_out:
      - L47
      sources_out:
      - S6
      min_fault_a: 1013.9454957751027
      sGroup: 2
    - lines_out:
      - L612
      sources_out:
      - S2
      min_fault_a: 1013.1187065262043
      sGroup: 2
    - lines_out:
      - L1213
      sources_out:
      - S2
      min_fault_a: 1012.952285676778
      sGroup: 2
    - lines_out: []
      sources_out:
      - S2
      min_fault_a: 1012.6814652331938
      sGroup: 2
    - lines_out:
      - L914
      sources_out:
      - S2
      min_fault_a: 1012.423439613616
      sGroup: 2
    - lines_out:
      - L49
      sources_out:
      - S2
      min_fault_a: 1011.5529728164239
      sGroup: 2
    - lines_out:
      - L49
      sources_out:
      - S6
      min_fault_a: 1011.3500710428184
      sGroup: 2
    - lines_out:
      - L910
      sources_out:
      - S2
      min_fault_a: 1011.2035427973883
      sGroup: 2
    - lines_out:
      - L914
      sources_out:
      - S6
      min_fault_a: 1011.1838317053163
      sGroup: 2
    - lines_out:
      - L910
      sources_out:
      - S6
      min_fault_a: 1010.7301893090017
      sGroup: 2
    - lines_out:
      - L25
      sources_out:
      - S6
      min_fault_a: 1010.241847771863
      sGroup: 2
    - lines_out:
      - L79
      sources_out:
      - S6
      min_fault_a: 1008.662923089482
      sGroup: 2
    - lines_out:
      - L79
      sources_out:
      - S2
      min_fault_a: 1008.5492263428185
      sGroup: 2
    - lines_out:
      - L24
      sources_out:
      - S6
      min_fault_a: 1006.656981624668
      sGroup: 2
    - lines_out:
      - L56
      sources_out:
      - S2
      min_fault_a: 1005.7142279300335
      sGroup: 2
    - lines_out:
      - L34
      sources_out:
      - S2
      min_fault_a: 1004.307391056626
      sGroup: 2
    - lines_out:
      - L34
      sources_out:
      - S6
      min_fault_a: 1001.0698692222122
      sGroup: 2
    - lines_out:
      - L23
      sources_out:
      - S8
      min_fault_a: 970.5243608430194
      sGroup: 2
    - lines_out:
      - L611
      sources_out:
      - S8
      min_fault_a: 966.0973208241476
      sGroup: 2
    - lines_out:
      - L45
      sources_out:
      - S8
      min_fault_a: 966.0024172073034
      sGroup: 2
    - lines_out:
      - L1314
      sources_out:
      - S8
      min_fault_a: 964.2160305160429
      sGroup: 2
    - lines_out:
      - L1011
      sources_out:
      - S8
      min_fault_a: 963.5253935424472
      sGroup: 2
    - lines_out:
      - L613
      sources_out:
      - S8
      min_fault_a: 961.9916947189939
      sGroup: 2
    - lines_out:
      - L612
      sources_out:
      - S8
      min_fault_a: 960.7777249686752
      sGroup: 2
    - lines_out:
      - L1213
      sources_out:
      - S8
      min_fault_a: 960.5137278318358
      sGroup: 2
    - lines_out:
      - L914
      sources_out:
      - S8
      min_fault_a: 960.3330667765281
      sGroup: 2
    - lines_out: []
      sources_out:
      - S8
      min_fault_a: 960.247351486017
      sGroup: 2
    - lines_out:
      - L78
      sources_out:
      - S8
      min_fault_a: 960.2473337275404
      sGroup: 2
    - lines_out:
      - L78
      sources_out: []
      min_fault_a: 960.2473337275322
      sGroup: 2
    - lines_out:
      - L910
      sources_out:
      - S8
      min_fault_a: 959.0364802247951
      sGroup: 2
    - lines_out:
      - L49
      sources_out:
      - S8
      min_fault_a: 958.1364650964011
      sGroup: 2
    - lines_out:
      - L47
      sources_out:
      - S8
      min_fault_a: 957.6563968245979
      sGroup: 2
    - lines_out:
      - L79
      sources_out:
      - S8
      min_fault_a: 957.4432276507952
      sGroup: 2
    - lines_out:
      - L56
      sources_out:
      - S8
      min_fault_a: 957.0183529971073
      sGroup: 2
    - lines_out:
      - L25
      sources_out:
      - S8
      min_fault_a: 955.8755190581703
      sGroup: 2
    - lines_out:
      - L24
      sources_out:
      - S8
      min_fault_a: 951.5095296787232
      sGroup: 3
    - lines_out:
      - L15
      sources_out: []
      min_fault_a: 949.236287936913
      sGroup: 3
    - lines_out:
      - L34
      sources_out:
      - S8
      min_fault_a: 947.3624176155355
      sGroup: 3
    - lines_out:
      - L23
      sources_out: []
      min_fault_a: 928.9364188540316
      sGroup: 3
    - lines_out:
      - L611
      sources_out: []
      min_fault_a: 920.7682276735055
      sGroup: 3
    - lines_out:
      - L1314
      sources_out: []
      min_fault_a: 918.597386812953
      sGroup: 3
    - lines_out:
      - L1011
      sources_out: []
      min_fault_a: 918.1201496409335
      sGroup: 3
    - lines_out:
      - L613
      sources_out: []
      min_fault_a: 917.2676318058222
      sGroup: 3
    - lines_out:
      - L47
      sources_out: []
      min_fault_a: 916.755584064071
      sGroup: 3
    - lines_out:
      - L612
      sources_out: []
      min_fault_a: 916.295580778083
      sGroup: 3
    - lines_out:
      - L45
      sources_out: []
      min_fault_a: 916.2239335209146
      sGroup: 3
    - lines_out:
      - L1213
      sources_out: []
      min_fault_a: 916.0271495774124
      sGroup: 3
    - lines_out: []
      sources_out: []
      min_fault_a: 915.8228720018426
      sGroup: 3
    - lines_out:
      - L914
      sources_out: []
      min_fault_a: 914.7962540179834
      sGroup: 3
    - lines_out:
      - L49
      sources_out: []
      min_fault_a: 914.1229706728826
      sGroup: 3
    - lines_out:
      - L910
      sources_out: []
      min_fault_a: 913.7569887483164
      sGroup: 3
    - lines_out:
      - L24
      sources_out: []
      min_fault_a: 912.904768883611
      sGroup: 3
    - lines_out:
      - L25
      sources_out: []
      min_fault_a: 911.8510531346749
      sGroup: 3
    - lines_out:
      - L79
      sources_out: []
      min_fault_a: 910.8502753609029
      sGroup: 3
    - lines_out:
      - L56
      sources_out: []
      min_fault_a: 910.7976356695382
      sGroup: 3
    - lines_out:
      - L34
      sources_out: []
      min_fault_a: 905.4411205281345
      sGroup: 3
  R1213:
    relay: R1213
    width_a: 45.0
    groups:
    - sGroup: 1
      lower_a: 441.86974990638515
      upper_a: 486.86974990638515
      StrVal: 220.93487495319258
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 2
      lower_a: 351.86974990638515
      upper_a: 396.86974990638515
      StrVal: 189.77649943985855
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 3
      lower_a: 306.86974990638515
      upper_a: 351.86974990638515
      StrVal: 189.77649943985855
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 4
      lower_a: 261.86974990638515
      upper_a: 306.86974990638515
      StrVal: 189.77649943985855
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 5
      lower_a: 216.86974990638515
      upper_a: 261.86974990638515
      StrVal: 189.77649943985855
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 6
      lower_a: 171.86974990638515
      upper_a: 216.86974990638515
      StrVal: 171.86974990638515
      TmMult: 0.025
      curve: standard inverse/IEC
    selection:
    - lines_out:
      - L613
      sources_out:
      - S6
      min_fault_a: 486.86974990638515
      sGroup: 1
    - lines_out:
      - L613
      sources_out:
      - S1
      min_fault_a: 485.78449624810173
      sGroup: 1
    - lines_out:
      - L613
      sources_out:
      - S8
      min_fault_a: 479.29082464577704
      sGroup: 1
    - lines_out:
      - L613
      sources_out:
      - S3
      min_fault_a: 475.2211212455791
      sGroup: 1
    - lines_out:
      - L613
      sources_out: []
      min_fault_a: 473.1641069295191
      sGroup: 1
    - lines_out:
      - L613
      sources_out:
      - S2
      min_fault_a: 471.5882421449957
      sGroup: 1
    - lines_out:
      - L914
      sources_out:
      - S6
      min_fault_a: 360.4092019568835
      sGroup: 2
    - lines_out:
      - L1314
      sources_out:
      - S6
      min_fault_a: 343.82537983935606
      sGroup: 3
    - lines_out:
      - L914
      sources_out: []
      min_fault_a: 297.07172563959796
      sGroup: 4
    - lines_out:
      - L914
      sources_out:
      - S2
      min_fault_a: 286.790795254097
      sGroup: 4
    - lines_out:
      - L1314
      sources_out: []
      min_fault_a: 282.5589315215662
      sGroup: 4
    - lines_out:
      - L914
      sources_out:
      - S3
      min_fault_a: 280.56428569807974
      sGroup: 4
    - lines_out:
      - L611
      sources_out:
      - S1
      min_fault_a: 277.8607588487972
      sGroup: 4
    - lines_out:
      - L914
      sources_out:
      - S8
      min_fault_a: 276.96583225504054
      sGroup: 4
    - lines_out:
      - L611
      sources_out:
      - S8
      min_fault_a: 276.86510337079403
      sGroup: 4
    - lines_out:
      - L611
      sources_out:
      - S3
      min_fault_a: 274.90944123234647
      sGroup: 4
    - lines_out:
      - L1314
      sources_out:
      - S2
      min_fault_a: 273.6975617756447
      sGroup: 4
    - lines_out:
      - L611
      sources_out: []
      min_fault_a: 271.5102632140953
      sGroup: 4
    - lines_out:
      - L611
      sources_out:
      - S2
      min_fault_a: 271.456210846754
      sGroup: 4
    - lines_out:
      - L1314
      sources_out:
      - S3
      min_fault_a: 269.3626229760852
      sGroup: 4
    - lines_out:
      - L79
      sources_out:
      - S6
      min_fault_a: 267.5690546698139
      sGroup: 4
    - lines_out:
      - L914
      sources_out:
      - S1
      min_fault_a: 266.64697683543073
      sGroup: 4
    - lines_out:
      - L1314
      sources_out:
      - S8
      min_fault_a: 265.79369779342153
      sGroup: 4
    - lines_out:
      - L1011
      sources_out:
      - S1
      min_fault_a: 265.4883662806422
      sGroup: 4
    - lines_out:
      - L1011
      sources_out:
      - S8
      min_fault_a: 264.9112973216964
      sGroup: 4
    - lines_out:
      - L1011
      sources_out:
      - S3
      min_fault_a: 263.00518837899364
      sGroup: 4
    - lines_out:
      - L79
      sources_out:
      - S1
      min_fault_a: 262.73540292306
      sGroup: 4
    - lines_out:
      - L1011
      sources_out:
      - S2
      min_fault_a: 259.5038076961385
      sGroup: 5
    - lines_out:
      - L49
      sources_out:
      - S1
      min_fault_a: 259.0222508000444
      sGroup: 5
    - lines_out:
      - L47
      sources_out:
      - S6
      min_fault_a: 258.97531361355107
      sGroup: 5
    - lines_out:
      - L1011
      sources_out: []
      min_fault_a: 258.80531345274494
      sGroup: 5
    - lines_out:
      - L24
      sources_out:
      - S1
      min_fault_a: 258.63174576755756
      sGroup: 5
    - lines_out:
      - L34
      sources_out:
      - S1
      min_fault_a: 257.8837973905867
      sGroup: 5
    - lines_out: []
      sources_out:
      - S1
      min_fault_a: 257.0010508362635
      sGroup: 5
    - lines_out:
      - L47
      sources_out:
      - S1
      min_fault_a: 256.9974167667929
      sGroup: 5
    - lines_out:
      - L45
      sources_out:
      - S1
      min_fault_a: 256.52313465067203
      sGroup: 5
    - lines_out:
      - L12
      sources_out:
      - S1
      min_fault_a: 256.153004043723
      sGroup: 5
    - lines_out:
      - L15
      sources_out:
      - S1
      min_fault_a: 256.15249007265885
      sGroup: 5
    - lines_out:
      - L47
      sources_out:
      - S8
      min_fault_a: 256.0606192336184
      sGroup: 5
    - lines_out:
      - L79
      sources_out:
      - S8
      min_fault_a: 256.05309889547885
      sGroup: 5
    - lines_out:
      - L23
      sources_out:
      - S1
      min_fault_a: 255.57460804943523
      sGroup: 5
    - lines_out:
      - L79
      sources_out: []
      min_fault_a: 255.32989205059368
      sGroup: 5
    - lines_out:
      - L49
      sources_out:
      - S8
      min_fault_a: 255.08207409765475
      sGroup: 5
    - lines_out:
      - L79
      sources_out:
      - S3
      min_fault_a: 254.85874352439458
      sGroup: 5
    - lines_out:
      - L25
      sources_out:
      - S1
      min_fault_a: 254.63954526699806
      sGroup: 5
    - lines_out:
      - L34
      sources_out:
      - S8
      min_fault_a: 254.2809420927841
      sGroup: 5
    - lines_out:
      - L56
      sources_out:
      - S1
      min_fault_a: 254.2279673786958
      sGroup: 5
    - lines_out:
      - L45
      sources_out:
      - S8
      min_fault_a: 254.1477404195588
      sGroup: 5
    - lines_out:
      - L24
      sources_out:
      - S8
      min_fault_a: 254.13576918930136
      sGroup: 5
    - lines_out:
      - L79
      sources_out:
      - S2
      min_fault_a: 253.79048321761778
      sGroup: 5
    - lines_out:
      - L78
      sources_out:
      - S3
      min_fault_a: 253.34382145004028
      sGroup: 5
    - lines_out:
      - L45
      sources_out:
      - S3
      min_fault_a: 253.07464168724988
      sGroup: 5
    - lines_out: []
      sources_out:
      - S8
      min_fault_a: 252.9379751630212
      sGroup: 5
    - lines_out:
      - L78
      sources_out: []
      min_fault_a: 252.93797404978102
      sGroup: 5
    - lines_out:
      - L78
      sources_out:
      - S8
      min_fault_a: 252.93797404978037
      sGroup: 5
    - lines_out:
      - L12
      sources_out:
      - S8
      min_fault_a: 252.9205458862133
      sGroup: 5
    - lines_out:
      - L23
      sources_out:
      - S8
      min_fault_a: 252.2765352993988
      sGroup: 5
    - lines_out:
      - L24
      sources_out:
      - S3
      min_fault_a: 252.1507993601826
      sGroup: 5
    - lines_out:
      - L23
      sources_out:
      - S3
      min_fault_a: 251.8891208760448
      sGroup: 5
    - lines_out:
      - L34
      sources_out: []
      min_fault_a: 251.85817362539518
      sGroup: 5
    - lines_out:
      - L49
      sources_out: []
      min_fault_a: 251.83110840648965
      sGroup: 5
    - lines_out:
      - L78
      sources_out:
      - S2
      min_fault_a: 251.75255086592196
      sGroup: 5
    - lines_out:
      - L49
      sources_out:
      - S3
      min_fault_a: 251.5907209380005
      sGroup: 5
    - lines_out:
      - L24
      sources_out: []
      min_fault_a: 251.21779250215195
      sGroup: 5
    - lines_out:
      - L34
      sources_out:
      - S2
      min_fault_a: 251.18437489390064
      sGroup: 5
    - lines_out:
      - L12
      sources_out: []
      min_fault_a: 251.1070706398841
      sGroup: 5
    - lines_out:
      - L49
      sources_out:
      - S2
      min_fault_a: 251.0851826703831
      sGroup: 5
    - lines_out: []
      sources_out:
      - S3
      min_fault_a: 250.49740441656596
      sGroup: 5
    - lines_out:
      - L25
      sources_out:
      - S8
      min_fault_a: 250.46781890041515
      sGroup: 5
    - lines_out:
      - L56
      sources_out: []
      min_fault_a: 250.31286858289315
      sGroup: 5
    - lines_out:
      - L34
      sources_out:
      - S3
      min_fault_a: 250.2807281141654
      sGroup: 5
    - lines_out:
      - L24
      sources_out:
      - S2
      min_fault_a: 250.14205873373893
      sGroup: 5
    - lines_out: []
      sources_out: []
      min_fault_a: 250.13565218885097
      sGroup: 5
    - lines_out:
      - L45
      sources_out:
      - S2
      min_fault_a: 250.03244801969328
      sGroup: 5
    - lines_out:
      - L12
      sources_out:
      - S3
      min_fault_a: 250.01286112815677
      sGroup: 5
    - lines_out:
      - L47
      sources_out: []
      min_fault_a: 249.88377909331106
      sGroup: 5
    - lines_out:
      - L1314
      sources_out:
      - S1
      min_fault_a: 249.76327501008484
      sGroup: 5
    - lines_out: []
      sources_out:
      - S2
      min_fault_a: 249.6390472231823
      sGroup: 5
    - lines_out:
      - L15
      sources_out: []
      min_fault_a: 249.52047510075914
      sGroup: 5
    - lines_out:
      - L47
      sources_out:
      - S3
      min_fault_a: 249.33313061707148
      sGroup: 5
    - lines_out:
      - L45
      sources_out: []
      min_fault_a: 249.3312459804052
      sGroup: 5
    - lines_out:
      - L25
      sources_out:
      - S3
      min_fault_a: 249.2907432090563
      sGroup: 5
    - lines_out:
      - L23
      sources_out: []
      min_fault_a: 249.21845883218356
      sGroup: 5
    - lines_out:
      - L25
      sources_out:
      - S2
      min_fault_a: 249.01970078748136
      sGroup: 5
    - lines_out:
      - L47
      sources_out:
      - S2
      min_fault_a: 249.00670097935682
      sGroup: 5
    - lines_out:
      - L78
      sources_out:
      - S6
      min_fault_a: 248.77795799973907
      sGroup: 5
    - lines_out:
      - L12
      sources_out:
      - S2
      min_fault_a: 248.5533451473897
      sGroup: 5
    - lines_out:
      - L15
      sources_out:
      - S8
      min_fault_a: 248.5347789444774
      sGroup: 5
    - lines_out:
      - L23
      sources_out:
      - S2
      min_fault_a: 248.49193094239618
      sGroup: 5
    - lines_out:
      - L56
      sources_out:
      - S2
      min_fault_a: 247.93070042640284
      sGroup: 5
    - lines_out:
      - L25
      sources_out: []
      min_fault_a: 247.77841652442422
      sGroup: 5
    - lines_out:
      - L56
      sources_out:
      - S8
      min_fault_a: 247.31635263405624
      sGroup: 5
    - lines_out:
      - L910
      sources_out:
      - S1
      min_fault_a: 246.60648047257928
      sGroup: 5
    - lines_out:
      - L56
      sources_out:
      - S3
      min_fault_a: 246.53133780305146
      sGroup: 5
    - lines_out:
      - L910
      sources_out:
      - S8
      min_fault_a: 246.39320265259207
      sGroup: 5
    - lines_out:
      - L15
      sources_out:
      - S2
      min_fault_a: 244.41274989771142
      sGroup: 5
    - lines_out:
      - L910
      sources_out:
      - S3
      min_fault_a: 243.88374118944765
      sGroup: 5
    - lines_out:
      - L45
      sources_out:
      - S6
      min_fault_a: 243.50650764348313
      sGroup: 5
    - lines_out:
      - L15
      sources_out:
      - S3
      min_fault_a: 243.27082037774605
      sGroup: 5
    - lines_out:
      - L910
      sources_out:
      - S2
      min_fault_a: 240.98237177568387
      sGroup: 5
    - lines_out:
      - L78
      sources_out:
      - S1
      min_fault_a: 240.51240226903718
      sGroup: 5
    - lines_out:
      - L910
      sources_out: []
      min_fault_a: 240.11983468526734
      sGroup: 5
    - lines_out:
      - L24
      sources_out:
      - S6
      min_fault_a: 238.13635305115534
      sGroup: 5
    - lines_out:
      - L49
      sources_out:
      - S6
      min_fault_a: 236.5233456414012
      sGroup: 5
    - lines_out:
      - L34
      sources_out:
      - S6
      min_fault_a: 235.00829323896016
      sGroup: 5
    - lines_out: []
      sources_out:
      - S6
      min_fault_a: 232.5256802464847
      sGroup: 5
    - lines_out:
      - L23
      sources_out:
      - S6
      min_fault_a: 230.26539146262297
      sGroup: 5
    - lines_out:
      - L25
      sources_out:
      - S6
      min_fault_a: 226.53270979350472
      sGroup: 5
    - lines_out:
      - L12
      sources_out:
      - S6
      min_fault_a: 222.5582221401324
      sGroup: 5
    - lines_out:
      - L611
      sources_out:
      - S6
      min_fault_a: 208.09693918899313
      sGroup: 6
    - lines_out:
      - L1011
      sources_out:
      - S6
      min_fault_a: 205.82025157913162
      sGroup: 6
    - lines_out:
      - L910
      sources_out:
      - S6
      min_fault_a: 204.47515903839388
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
      lower_a: 847.9266890208515
      upper_a: 937.9266890208515
      StrVal: 423.96334451042577
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 2
      lower_a: 667.9266890208515
      upper_a: 757.9266890208515
      StrVal: 333.96334451042577
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 3
      lower_a: 577.9266890208515
      upper_a: 667.9266890208515
      StrVal: 288.96334451042577
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 4
      lower_a: 487.92668902085154
      upper_a: 577.9266890208515
      StrVal: 243.96334451042577
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 5
      lower_a: 397.92668902085154
      upper_a: 487.92668902085154
      StrVal: 198.96334451042577
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 6
      lower_a: 307.92668902085154
      upper_a: 397.92668902085154
      StrVal: 189.77649943985855
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 7
      lower_a: 217.92668902085154
      upper_a: 307.92668902085154
      StrVal: 189.77649943985855
      TmMult: 0.025
      curve: standard inverse/IEC
    selection:
    - lines_out:
      - L612
      sources_out:
      - S6
      min_fault_a: 937.9266890208515
      sGroup: 1
    - lines_out:
      - L612
      sources_out: []
      min_fault_a: 748.1968246776228
      sGroup: 2
    - lines_out:
      - L612
      sources_out:
      - S1
      min_fault_a: 734.2124712863205
      sGroup: 2
    - lines_out:
      - L612
      sources_out:
      - S2
      min_fault_a: 725.763319797921
      sGroup: 2
    - lines_out:
      - L612
      sources_out:
      - S8
      min_fault_a: 723.2163768881883
      sGroup: 2
    - lines_out:
      - L612
      sources_out:
      - S3
      min_fault_a: 716.5033222862121
      sGroup: 2
    - lines_out:
      - L910
      sources_out:
      - S6
      min_fault_a: 592.8263419876976
      sGroup: 3
    - lines_out:
      - L1011
      sources_out:
      - S6
      min_fault_a: 574.3923706606357
      sGroup: 4
    - lines_out:
      - L611
      sources_out:
      - S6
      min_fault_a: 553.5090302138823
      sGroup: 4
    - lines_out:
      - L78
      sources_out:
      - S6
      min_fault_a: 504.0192052801855
      sGroup: 4
    - lines_out:
      - L56
      sources_out:
      - S6
      min_fault_a: 487.9777346434869
      sGroup: 4
    - lines_out:
      - L79
      sources_out:
      - S6
      min_fault_a: 487.47379959034004
      sGroup: 5
    - lines_out:
      - L45
      sources_out:
      - S6
      min_fault_a: 486.8413322610383
      sGroup: 5
    - lines_out:
      - L47
      sources_out:
      - S6
      min_fault_a: 483.5774349314653
      sGroup: 5
    - lines_out:
      - L23
      sources_out:
      - S6
      min_fault_a: 477.4768889249424
      sGroup: 5
    - lines_out: []
      sources_out:
      - S6
      min_fault_a: 476.454822352413
      sGroup: 5
    - lines_out:
      - L25
      sources_out:
      - S6
      min_fault_a: 469.25358754781837
      sGroup: 5
    - lines_out:
      - L12
      sources_out:
      - S6
      min_fault_a: 454.98901167337976
      sGroup: 5
    - lines_out:
      - L1011
      sources_out: []
      min_fault_a: 452.8899229494938
      sGroup: 5
    - lines_out:
      - L24
      sources_out:
      - S6
      min_fault_a: 451.13460805108616
      sGroup: 5
    - lines_out:
      - L910
      sources_out: []
      min_fault_a: 447.9611672422782
      sGroup: 5
    - lines_out:
      - L34
      sources_out:
      - S6
      min_fault_a: 442.74854017103496
      sGroup: 5
    - lines_out:
      - L611
      sources_out: []
      min_fault_a: 440.5508260160717
      sGroup: 5
    - lines_out:
      - L49
      sources_out:
      - S6
      min_fault_a: 440.2288104971496
      sGroup: 5
    - lines_out:
      - L910
      sources_out:
      - S8
      min_fault_a: 434.21106532021446
      sGroup: 5
    - lines_out:
      - L47
      sources_out: []
      min_fault_a: 424.5411566351492
      sGroup: 5
    - lines_out:
      - L910
      sources_out:
      - S1
      min_fault_a: 422.3708628843654
      sGroup: 5
    - lines_out:
      - L1011
      sources_out:
      - S1
      min_fault_a: 422.16827051659914
      sGroup: 5
    - lines_out:
      - L1011
      sources_out:
      - S8
      min_fault_a: 420.95572994572734
      sGroup: 5
    - lines_out:
      - L15
      sources_out:
      - S6
      min_fault_a: 420.0826307429448
      sGroup: 5
    - lines_out:
      - L1011
      sources_out:
      - S2
      min_fault_a: 418.05517012168
      sGroup: 5
    - lines_out:
      - L910
      sources_out:
      - S2
      min_fault_a: 417.6497434758272
      sGroup: 5
    - lines_out:
      - L611
      sources_out:
      - S1
      min_fault_a: 413.5729524951722
      sGroup: 5
    - lines_out:
      - L45
      sources_out: []
      min_fault_a: 412.66896160512965
      sGroup: 5
    - lines_out:
      - L611
      sources_out:
      - S2
      min_fault_a: 411.4359172532297
      sGroup: 5
    - lines_out:
      - L47
      sources_out:
      - S2
      min_fault_a: 410.4034423795699
      sGroup: 5
    - lines_out:
      - L45
      sources_out:
      - S8
      min_fault_a: 405.5002996273501
      sGroup: 5
    - lines_out:
      - L910
      sources_out:
      - S3
      min_fault_a: 403.97432621602627
      sGroup: 5
    - lines_out:
      - L611
      sources_out:
      - S8
      min_fault_a: 400.3861893357285
      sGroup: 5
    - lines_out: []
      sources_out:
      - S8
      min_fault_a: 400.33353969046226
      sGroup: 5
    - lines_out:
      - L78
      sources_out:
      - S8
      min_fault_a: 400.333525058849
      sGroup: 5
    - lines_out:
      - L78
      sources_out: []
      min_fault_a: 400.33352505884824
      sGroup: 5
    - lines_out:
      - L1011
      sources_out:
      - S3
      min_fault_a: 399.63705927411877
      sGroup: 5
    - lines_out:
      - L23
      sources_out:
      - S8
      min_fault_a: 399.3969624584474
      sGroup: 5
    - lines_out:
      - L23
      sources_out: []
      min_fault_a: 399.16246042574005
      sGroup: 5
    - lines_out: []
      sources_out: []
      min_fault_a: 398.7408083242399
      sGroup: 5
    - lines_out:
      - L47
      sources_out:
      - S3
      min_fault_a: 398.03307658751515
      sGroup: 5
    - lines_out:
      - L47
      sources_out:
      - S8
      min_fault_a: 397.1808426274642
      sGroup: 6
    - lines_out:
      - L12
      sources_out: []
      min_fault_a: 394.1328868362754
      sGroup: 6
    - lines_out:
      - L45
      sources_out:
      - S2
      min_fault_a: 392.3070112429408
      sGroup: 6
    - lines_out:
      - L611
      sources_out:
      - S3
      min_fault_a: 391.8875667504664
      sGroup: 6
    - lines_out:
      - L79
      sources_out: []
      min_fault_a: 389.0184641741291
      sGroup: 6
    - lines_out:
      - L25
      sources_out:
      - S8
      min_fault_a: 388.0223730264616
      sGroup: 6
    - lines_out:
      - L56
      sources_out:
      - S1
      min_fault_a: 387.12313283181845
      sGroup: 6
    - lines_out:
      - L24
      sources_out: []
      min_fault_a: 386.45309036968916
      sGroup: 6
    - lines_out:
      - L12
      sources_out:
      - S8
      min_fault_a: 385.37643225072213
      sGroup: 6
    - lines_out:
      - L25
      sources_out: []
      min_fault_a: 384.42663863754444
      sGroup: 6
    - lines_out:
      - L45
      sources_out:
      - S1
      min_fault_a: 384.3882764574553
      sGroup: 6
    - lines_out:
      - L613
      sources_out:
      - S6
      min_fault_a: 383.0576509023656
      sGroup: 6
    - lines_out:
      - L23
      sources_out:
      - S2
      min_fault_a: 382.32807246092335
      sGroup: 6
    - lines_out: []
      sources_out:
      - S2
      min_fault_a: 380.7183639238362
      sGroup: 6
    - lines_out:
      - L47
      sources_out:
      - S1
      min_fault_a: 379.86437757918725
      sGroup: 6
    - lines_out:
      - L23
      sources_out:
      - S1
      min_fault_a: 378.30915369206866
      sGroup: 6
    - lines_out:
      - L78
      sources_out:
      - S2
      min_fault_a: 378.29842173283674
      sGroup: 6
    - lines_out:
      - L56
      sources_out:
      - S8
      min_fault_a: 378.0550583401786
      sGroup: 6
    - lines_out:
      - L45
      sources_out:
      - S3
      min_fault_a: 377.9335188170519
      sGroup: 6
    - lines_out: []
      sources_out:
      - S1
      min_fault_a: 377.57280684960386
      sGroup: 6
    - lines_out:
      - L12
      sources_out:
      - S1
      min_fault_a: 377.5435410077966
      sGroup: 6
    - lines_out:
      - L25
      sources_out:
      - S1
      min_fault_a: 377.5417042228802
      sGroup: 6
    - lines_out:
      - L15
      sources_out:
      - S1
      min_fault_a: 377.5415788282232
      sGroup: 6
    - lines_out:
      - L34
      sources_out: []
      min_fault_a: 375.93147124642144
      sGroup: 6
    - lines_out:
      - L56
      sources_out: []
      min_fault_a: 375.69275752300155
      sGroup: 6
    - lines_out:
      - L79
      sources_out:
      - S2
      min_fault_a: 375.1441500051468
      sGroup: 6
    - lines_out:
      - L24
      sources_out:
      - S2
      min_fault_a: 374.1856006500592
      sGroup: 6
    - lines_out:
      - L24
      sources_out:
      - S1
      min_fault_a: 372.5092866043651
      sGroup: 6
    - lines_out:
      - L24
      sources_out:
      - S8
      min_fault_a: 371.8765546649854
      sGroup: 6
    - lines_out:
      - L79
      sources_out:
      - S8
      min_fault_a: 370.42175395255373
      sGroup: 6
    - lines_out:
      - L25
      sources_out:
      - S2
      min_fault_a: 370.1604225138012
      sGroup: 6
    - lines_out:
      - L56
      sources_out:
      - S2
      min_fault_a: 368.9086187402013
      sGroup: 6
    - lines_out:
      - L34
      sources_out:
      - S1
      min_fault_a: 368.07685436388675
      sGroup: 6
    - lines_out: []
      sources_out:
      - S3
      min_fault_a: 367.73214160198364
      sGroup: 6
    - lines_out:
      - L15
      sources_out: []
      min_fault_a: 366.7961346192837
      sGroup: 6
    - lines_out:
      - L23
      sources_out:
      - S3
      min_fault_a: 365.55281035869996
      sGroup: 6
    - lines_out:
      - L49
      sources_out: []
      min_fault_a: 364.9285740900721
      sGroup: 6
    - lines_out:
      - L79
      sources_out:
      - S3
      min_fault_a: 363.8277801366651
      sGroup: 6
    - lines_out:
      - L49
      sources_out:
      - S8
      min_fault_a: 363.37420469544827
      sGroup: 6
    - lines_out:
      - L12
      sources_out:
      - S2
      min_fault_a: 363.16189570038256
      sGroup: 6
    - lines_out:
      - L56
      sources_out:
      - S3
      min_fault_a: 363.0135718948556
      sGroup: 6
    - lines_out:
      - L49
      sources_out:
      - S1
      min_fault_a: 361.81965234984193
      sGroup: 6
    - lines_out:
      - L34
      sources_out:
      - S2
      min_fault_a: 361.4412052736277
      sGroup: 6
    - lines_out:
      - L34
      sources_out:
      - S3
      min_fault_a: 361.1249917210509
      sGroup: 6
    - lines_out:
      - L34
      sources_out:
      - S8
      min_fault_a: 359.90541205935335
      sGroup: 6
    - lines_out:
      - L24
      sources_out:
      - S3
      min_fault_a: 359.8423851413633
      sGroup: 6
    - lines_out:
      - L25
      sources_out:
      - S3
      min_fault_a: 359.26283726523695
      sGroup: 6
    - lines_out:
      - L78
      sources_out:
      - S3
      min_fault_a: 355.3217778815009
      sGroup: 6
    - lines_out:
      - L15
      sources_out:
      - S2
      min_fault_a: 354.4305576601528
      sGroup: 6
    - lines_out:
      - L914
      sources_out:
      - S6
      min_fault_a: 354.03192738849714
      sGroup: 6
    - lines_out:
      - L49
      sources_out:
      - S2
      min_fault_a: 350.86343613919985
      sGroup: 6
    - lines_out:
      - L12
      sources_out:
      - S3
      min_fault_a: 350.33694095901257
      sGroup: 6
    - lines_out:
      - L15
      sources_out:
      - S3
      min_fault_a: 347.21216078609217
      sGroup: 6
    - lines_out:
      - L79
      sources_out:
      - S1
      min_fault_a: 346.9571094046628
      sGroup: 6
    - lines_out:
      - L15
      sources_out:
      - S8
      min_fault_a: 346.7911152016702
      sGroup: 6
    - lines_out:
      - L1314
      sources_out:
      - S6
      min_fault_a: 343.8253797354568
      sGroup: 6
    - lines_out:
      - L49
      sources_out:
      - S3
      min_fault_a: 343.7446253702305
      sGroup: 6
    - lines_out:
      - L613
      sources_out:
      - S1
      min_fault_a: 342.2885447753423
      sGroup: 6
    - lines_out:
      - L613
      sources_out: []
      min_fault_a: 338.92541384164866
      sGroup: 6
    - lines_out:
      - L613
      sources_out:
      - S8
      min_fault_a: 331.7766807152193
      sGroup: 6
    - lines_out:
      - L78
      sources_out:
      - S1
      min_fault_a: 330.7347518449731
      sGroup: 6
    - lines_out:
      - L613
      sources_out:
      - S2
      min_fault_a: 324.3755712073929
      sGroup: 6
    - lines_out:
      - L613
      sources_out:
      - S3
      min_fault_a: 314.66057816725845
      sGroup: 6
    - lines_out:
      - L914
      sources_out: []
      min_fault_a: 286.57796675485474
      sGroup: 7
    - lines_out:
      - L1314
      sources_out: []
      min_fault_a: 282.55893143269924
      sGroup: 7
    - lines_out:
      - L914
      sources_out:
      - S2
      min_fault_a: 276.600258924426
      sGroup: 7
    - lines_out:
      - L1314
      sources_out:
      - S2
      min_fault_a: 273.6975616853982
      sGroup: 7
    - lines_out:
      - L914
      sources_out:
      - S3
      min_fault_a: 271.40398495546344
      sGroup: 7
    - lines_out:
      - L1314
      sources_out:
      - S3
      min_fault_a: 269.362622887309
      sGroup: 7
    - lines_out:
      - L914
      sources_out:
      - S8
      min_fault_a: 268.35030401845137
      sGroup: 7
    - lines_out:
      - L914
      sources_out:
      - S1
      min_fault_a: 266.0238793993684
      sGroup: 7
    - lines_out:
      - L1314
      sources_out:
      - S8
      min_fault_a: 265.79369770323063
      sGroup: 7
    - lines_out:
      - L1314
      sources_out:
      - S1
      min_fault_a: 249.7632749244973
      sGroup: 7
  R1314:
    relay: R1314
    width_a: 80.0
    groups:
    - sGroup: 1
      lower_a: 721.8753537627223
      upper_a: 801.8753537627223
      StrVal: 360.93767688136114
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 2
      lower_a: 561.8753537627223
      upper_a: 641.8753537627223
      StrVal: 302.03944152740786
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 3
      lower_a: 481.8753537627223
      upper_a: 561.8753537627223
      StrVal: 302.03944152740786
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 4
      lower_a: 401.8753537627223
      upper_a: 481.8753537627223
      StrVal: 302.03944152740786
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 5
      lower_a: 321.8753537627223
      upper_a: 401.8753537627223
      StrVal: 302.03944152740786
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 6
      lower_a: 241.87535376272228
      upper_a: 321.8753537627223
      StrVal: 241.87535376272228
      TmMult: 0.025
      curve: standard inverse/IEC
    selection:
    - lines_out:
      - L914
      sources_out:
      - S6
      min_fault_a: 801.8753537627223
      sGroup: 1
    - lines_out:
      - L914
      sources_out: []
      min_fault_a: 631.352948867704
      sGroup: 2
    - lines_out:
      - L914
      sources_out:
      - S2
      min_fault_a: 616.5304456963222
      sGroup: 2
    - lines_out:
      - L914
      sources_out:
      - S8
      min_fault_a: 613.2239983928778
      sGroup: 2
    - lines_out:
      - L914
      sources_out:
      - S1
      min_fault_a: 613.190567967478
      sGroup: 2
    - lines_out:
      - L914
      sources_out:
      - S3
      min_fault_a: 612.8375972764518
      sGroup: 2
    - lines_out:
      - L611
      sources_out:
      - S8
      min_fault_a: 592.6801106249598
      sGroup: 2
    - lines_out:
      - L611
      sources_out:
      - S3
      min_fault_a: 587.5003125760414
      sGroup: 2
    - lines_out:
      - L611
      sources_out:
      - S1
      min_fault_a: 587.3997021663805
      sGroup: 2
    - lines_out:
      - L611
      sources_out:
      - S2
      min_fault_a: 576.4864538386084
      sGroup: 2
    - lines_out:
      - L611
      sources_out: []
      min_fault_a: 573.2361577976432
      sGroup: 2
    - lines_out:
      - L1011
      sources_out:
      - S8
      min_fault_a: 560.133970148186
      sGroup: 3
    - lines_out:
      - L1011
      sources_out:
      - S3
      min_fault_a: 555.0732249721265
      sGroup: 3
    - lines_out:
      - L1011
      sources_out:
      - S1
      min_fault_a: 553.8581527343711
      sGroup: 3
    - lines_out:
      - L1011
      sources_out:
      - S2
      min_fault_a: 543.9162548305808
      sGroup: 3
    - lines_out:
      - L1011
      sources_out: []
      min_fault_a: 540.5630708704635
      sGroup: 3
    - lines_out:
      - L79
      sources_out:
      - S6
      min_fault_a: 513.0878957391755
      sGroup: 3
    - lines_out:
      - L79
      sources_out:
      - S1
      min_fault_a: 512.9330466126299
      sGroup: 3
    - lines_out:
      - L47
      sources_out:
      - S8
      min_fault_a: 509.792923718147
      sGroup: 3
    - lines_out:
      - L910
      sources_out:
      - S8
      min_fault_a: 508.4342345018639
      sGroup: 3
    - lines_out:
      - L34
      sources_out:
      - S1
      min_fault_a: 507.2660334598391
      sGroup: 3
    - lines_out:
      - L49
      sources_out:
      - S1
      min_fault_a: 506.5879611928777
      sGroup: 3
    - lines_out:
      - L24
      sources_out:
      - S1
      min_fault_a: 506.5509601368827
      sGroup: 3
    - lines_out:
      - L34
      sources_out:
      - S8
      min_fault_a: 506.1922467422111
      sGroup: 3
    - lines_out:
      - L78
      sources_out:
      - S3
      min_fault_a: 506.093101599473
      sGroup: 3
    - lines_out:
      - L24
      sources_out:
      - S8
      min_fault_a: 505.6163682173588
      sGroup: 3
    - lines_out:
      - L49
      sources_out:
      - S8
      min_fault_a: 505.4568965194344
      sGroup: 3
    - lines_out:
      - L45
      sources_out:
      - S8
      min_fault_a: 504.97879319996093
      sGroup: 3
    - lines_out:
      - L45
      sources_out:
      - S3
      min_fault_a: 504.8184251325862
      sGroup: 3
    - lines_out:
      - L79
      sources_out:
      - S8
      min_fault_a: 504.36959259922844
      sGroup: 3
    - lines_out:
      - L79
      sources_out:
      - S3
      min_fault_a: 504.14865175882034
      sGroup: 3
    - lines_out:
      - L910
      sources_out:
      - S3
      min_fault_a: 503.61929268555446
      sGroup: 3
    - lines_out:
      - L910
      sources_out:
      - S1
      min_fault_a: 502.029897625898
      sGroup: 3
    - lines_out:
      - L45
      sources_out:
      - S1
      min_fault_a: 501.8000160741911
      sGroup: 3
    - lines_out: []
      sources_out:
      - S1
      min_fault_a: 501.56867953954054
      sGroup: 3
    - lines_out:
      - L47
      sources_out:
      - S1
      min_fault_a: 501.47708593572287
      sGroup: 3
    - lines_out:
      - L24
      sources_out:
      - S3
      min_fault_a: 501.17064110022676
      sGroup: 3
    - lines_out:
      - L79
      sources_out: []
      min_fault_a: 500.532221923025
      sGroup: 3
    - lines_out:
      - L23
      sources_out:
      - S3
      min_fault_a: 500.290493363248
      sGroup: 3
    - lines_out:
      - L78
      sources_out:
      - S2
      min_fault_a: 500.2267794241991
      sGroup: 3
    - lines_out:
      - L12
      sources_out:
      - S8
      min_fault_a: 499.8073967403039
      sGroup: 3
    - lines_out: []
      sources_out:
      - S8
      min_fault_a: 499.7613738767916
      sGroup: 3
    - lines_out:
      - L78
      sources_out: []
      min_fault_a: 499.76136941980235
      sGroup: 3
    - lines_out:
      - L78
      sources_out:
      - S8
      min_fault_a: 499.761369419801
      sGroup: 3
    - lines_out:
      - L79
      sources_out:
      - S2
      min_fault_a: 499.2087962287392
      sGroup: 3
    - lines_out:
      - L12
      sources_out:
      - S1
      min_fault_a: 499.1265660283686
      sGroup: 3
    - lines_out:
      - L15
      sources_out:
      - S1
      min_fault_a: 499.1232281707161
      sGroup: 3
    - lines_out:
      - L49
      sources_out:
      - S3
      min_fault_a: 498.5014812007975
      sGroup: 3
    - lines_out:
      - L23
      sources_out:
      - S1
      min_fault_a: 497.62283642472556
      sGroup: 3
    - lines_out:
      - L23
      sources_out:
      - S8
      min_fault_a: 497.4710553486489
      sGroup: 3
    - lines_out:
      - L56
      sources_out:
      - S1
      min_fault_a: 496.1423455668347
      sGroup: 3
    - lines_out:
      - L12
      sources_out:
      - S3
      min_fault_a: 495.89610991216034
      sGroup: 3
    - lines_out: []
      sources_out:
      - S3
      min_fault_a: 495.4336542356545
      sGroup: 3
    - lines_out:
      - L34
      sources_out: []
      min_fault_a: 495.3552624596773
      sGroup: 3
    - lines_out:
      - L25
      sources_out:
      - S1
      min_fault_a: 494.81374032809515
      sGroup: 3
    - lines_out:
      - L34
      sources_out:
      - S3
      min_fault_a: 494.5978141256857
      sGroup: 3
    - lines_out:
      - L34
      sources_out:
      - S2
      min_fault_a: 494.34213858720557
      sGroup: 3
    - lines_out:
      - L49
      sources_out: []
      min_fault_a: 494.2988900334362
      sGroup: 3
    - lines_out:
      - L49
      sources_out:
      - S2
      min_fault_a: 493.2037830656431
      sGroup: 3
    - lines_out:
      - L24
      sources_out: []
      min_fault_a: 493.0661812290194
      sGroup: 3
    - lines_out:
      - L25
      sources_out:
      - S8
      min_fault_a: 492.7380236518636
      sGroup: 3
    - lines_out:
      - L45
      sources_out:
      - S2
      min_fault_a: 492.41233455922014
      sGroup: 3
    - lines_out:
      - L910
      sources_out:
      - S2
      min_fault_a: 492.1811521078527
      sGroup: 3
    - lines_out:
      - L25
      sources_out:
      - S3
      min_fault_a: 491.94057690766596
      sGroup: 3
    - lines_out:
      - L47
      sources_out:
      - S3
      min_fault_a: 491.6173944367301
      sGroup: 3
    - lines_out:
      - L24
      sources_out:
      - S2
      min_fault_a: 491.4760952959242
      sGroup: 3
    - lines_out:
      - L47
      sources_out:
      - S6
      min_fault_a: 490.8956049177292
      sGroup: 3
    - lines_out:
      - L56
      sources_out: []
      min_fault_a: 489.92288232867463
      sGroup: 3
    - lines_out:
      - L12
      sources_out:
      - S2
      min_fault_a: 489.82474064512996
      sGroup: 3
    - lines_out:
      - L15
      sources_out:
      - S8
      min_fault_a: 489.7352888505356
      sGroup: 3
    - lines_out: []
      sources_out:
      - S2
      min_fault_a: 489.70440103051186
      sGroup: 3
    - lines_out:
      - L12
      sources_out: []
      min_fault_a: 489.4224410512537
      sGroup: 3
    - lines_out: []
      sources_out: []
      min_fault_a: 489.346946354568
      sGroup: 3
    - lines_out:
      - L910
      sources_out: []
      min_fault_a: 489.24510447938826
      sGroup: 3
    - lines_out:
      - L47
      sources_out: []
      min_fault_a: 488.46640439180374
      sGroup: 3
    - lines_out:
      - L45
      sources_out: []
      min_fault_a: 488.42147791704883
      sGroup: 3
    - lines_out:
      - L25
      sources_out:
      - S2
      min_fault_a: 487.92453866391384
      sGroup: 3
    - lines_out:
      - L15
      sources_out: []
      min_fault_a: 487.7791747578479
      sGroup: 3
    - lines_out:
      - L47
      sources_out:
      - S2
      min_fault_a: 487.5897241400058
      sGroup: 3
    - lines_out:
      - L56
      sources_out:
      - S2
      min_fault_a: 487.0784026183364
      sGroup: 3
    - lines_out:
      - L23
      sources_out: []
      min_fault_a: 486.19284374318556
      sGroup: 3
    - lines_out:
      - L23
      sources_out:
      - S2
      min_fault_a: 485.7413607613033
      sGroup: 3
    - lines_out:
      - L56
      sources_out:
      - S8
      min_fault_a: 485.5614679910986
      sGroup: 3
    - lines_out:
      - L56
      sources_out:
      - S3
      min_fault_a: 484.595903920464
      sGroup: 3
    - lines_out:
      - L25
      sources_out: []
      min_fault_a: 482.6229791073153
      sGroup: 3
    - lines_out:
      - L15
      sources_out:
      - S3
      min_fault_a: 479.07805135701517
      sGroup: 4
    - lines_out:
      - L15
      sources_out:
      - S2
      min_fault_a: 477.7890908422738
      sGroup: 4
    - lines_out:
      - L78
      sources_out:
      - S1
      min_fault_a: 476.43826475225205
      sGroup: 4
    - lines_out:
      - L612
      sources_out:
      - S1
      min_fault_a: 465.85793347889137
      sGroup: 4
    - lines_out:
      - L612
      sources_out:
      - S8
      min_fault_a: 464.13625605861495
      sGroup: 4
    - lines_out:
      - L612
      sources_out:
      - S3
      min_fault_a: 460.14833705622453
      sGroup: 4
    - lines_out:
      - L78
      sources_out:
      - S6
      min_fault_a: 459.66111993835756
      sGroup: 4
    - lines_out:
      - L45
      sources_out:
      - S6
      min_fault_a: 456.325375973143
      sGroup: 4
    - lines_out:
      - L612
      sources_out:
      - S2
      min_fault_a: 454.76291388478285
      sGroup: 4
    - lines_out:
      - L612
      sources_out: []
      min_fault_a: 454.4607381907813
      sGroup: 4
    - lines_out:
      - L49
      sources_out:
      - S6
      min_fault_a: 450.79634894147557
      sGroup: 4
    - lines_out:
      - L24
      sources_out:
      - S6
      min_fault_a: 447.87268873317635
      sGroup: 4
    - lines_out:
      - L611
      sources_out:
      - S6
      min_fault_a: 446.72580187771285
      sGroup: 4
    - lines_out:
      - L1213
      sources_out:
      - S1
      min_fault_a: 443.40405122734677
      sGroup: 4
    - lines_out:
      - L34
      sources_out:
      - S6
      min_fault_a: 441.76681457205655
      sGroup: 4
    - lines_out:
      - L1213
      sources_out:
      - S8
      min_fault_a: 441.3730342652138
      sGroup: 4
    - lines_out:
      - L1213
      sources_out:
      - S3
      min_fault_a: 437.4880539114683
      sGroup: 4
    - lines_out:
      - L1011
      sources_out:
      - S6
      min_fault_a: 437.0352760858499
      sGroup: 4
    - lines_out:
      - L1213
      sources_out: []
      min_fault_a: 431.5715066337024
      sGroup: 4
    - lines_out:
      - L1213
      sources_out:
      - S2
      min_fault_a: 431.3316952868617
      sGroup: 4
    - lines_out: []
      sources_out:
      - S6
      min_fault_a: 429.6155053614845
      sGroup: 4
    - lines_out:
      - L910
      sources_out:
      - S6
      min_fault_a: 423.37669673669376
      sGroup: 4
    - lines_out:
      - L23
      sources_out:
      - S6
      min_fault_a: 422.63153759553904
      sGroup: 4
    - lines_out:
      - L25
      sources_out:
      - S6
      min_fault_a: 418.581172836076
      sGroup: 4
    - lines_out:
      - L12
      sources_out:
      - S6
      min_fault_a: 411.4930269241035
      sGroup: 4
    - lines_out:
      - L612
      sources_out:
      - S6
      min_fault_a: 396.3210066645822
      sGroup: 5
    - lines_out:
      - L1213
      sources_out:
      - S6
      min_fault_a: 392.8402600251402
      sGroup: 5
    - lines_out:
      - L613
      sources_out:
      - S1
      min_fault_a: 382.99489543446794
      sGroup: 5
    - lines_out:
      - L613
      sources_out:
      - S8
      min_fault_a: 382.5412004463988
      sGroup: 5
    - lines_out:
      - L613
      sources_out:
      - S3
      min_fault_a: 379.6511125326532
      sGroup: 5
    - lines_out:
      - L613
      sources_out:
      - S2
      min_fault_a: 374.77291613809433
      sGroup: 5
    - lines_out:
      - L613
      sources_out: []
      min_fault_a: 374.4871058794554
      sGroup: 5
    - lines_out:
      - L15
      sources_out:
      - S6
      min_fault_a: 335.37831996796126
      sGroup: 5
    - lines_out:
      - L613
      sources_out:
      - S6
      min_fault_a: 317.02725706564405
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
      lower_a: 506.7724399855657
      upper_a: 561.7724399855657
      StrVal: 302.03944152740786
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 2
      lower_a: 451.7724399855657
      upper_a: 506.7724399855657
      StrVal: 302.03944152740786
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 3
      lower_a: 396.7724399855657
      upper_a: 451.7724399855657
      StrVal: 302.03944152740786
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 4
      lower_a: 341.7724399855657
      upper_a: 396.7724399855657
      StrVal: 302.03944152740786
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 5
      lower_a: 286.7724399855657
      upper_a: 341.7724399855657
      StrVal: 286.7724399855657
      TmMult: 0.025
      curve: standard inverse/IEC
    selection:
    - lines_out:
      - L910
      sources_out:
      - S6
      min_fault_a: 561.7724399855657
      sGroup: 1
    - lines_out:
      - L611
      sources_out:
      - S6
      min_fault_a: 552.9623793944384
      sGroup: 1
    - lines_out:
      - L56
      sources_out:
      - S6
      min_fault_a: 549.9372596593561
      sGroup: 1
    - lines_out:
      - L1011
      sources_out:
      - S6
      min_fault_a: 548.2440158725511
      sGroup: 1
    - lines_out:
      - L613
      sources_out:
      - S6
      min_fault_a: 545.3109608041169
      sGroup: 1
    - lines_out:
      - L613
      sources_out:
      - S1
      min_fault_a: 520.8802403483419
      sGroup: 1
    - lines_out:
      - L613
      sources_out: []
      min_fault_a: 514.2162604205466
      sGroup: 1
    - lines_out:
      - L613
      sources_out:
      - S8
      min_fault_a: 512.3260910335682
      sGroup: 1
    - lines_out:
      - L910
      sources_out:
      - S8
      min_fault_a: 494.8159430223314
      sGroup: 2
    - lines_out:
      - L613
      sources_out:
      - S2
      min_fault_a: 493.09474503624295
      sGroup: 2
    - lines_out:
      - L78
      sources_out:
      - S6
      min_fault_a: 490.35722476886673
      sGroup: 2
    - lines_out:
      - L1011
      sources_out:
      - S8
      min_fault_a: 484.9115577399026
      sGroup: 2
    - lines_out:
      - L612
      sources_out:
      - S6
      min_fault_a: 484.816125300327
      sGroup: 2
    - lines_out:
      - L1213
      sources_out:
      - S6
      min_fault_a: 480.80944585775535
      sGroup: 2
    - lines_out:
      - L56
      sources_out:
      - S8
      min_fault_a: 480.2618451709181
      sGroup: 2
    - lines_out:
      - L613
      sources_out:
      - S3
      min_fault_a: 479.07984611339214
      sGroup: 2
    - lines_out:
      - L611
      sources_out:
      - S8
      min_fault_a: 471.8574421426076
      sGroup: 2
    - lines_out:
      - L910
      sources_out:
      - S1
      min_fault_a: 470.2602230023652
      sGroup: 2
    - lines_out:
      - L25
      sources_out:
      - S6
      min_fault_a: 469.527339113694
      sGroup: 2
    - lines_out:
      - L611
      sources_out: []
      min_fault_a: 468.75316014872465
      sGroup: 2
    - lines_out:
      - L910
      sources_out: []
      min_fault_a: 468.54914576757665
      sGroup: 2
    - lines_out:
      - L1011
      sources_out: []
      min_fault_a: 460.0793949987904
      sGroup: 2
    - lines_out:
      - L47
      sources_out:
      - S6
      min_fault_a: 458.9715472117884
      sGroup: 2
    - lines_out:
      - L1011
      sources_out:
      - S1
      min_fault_a: 455.49114717455575
      sGroup: 2
    - lines_out:
      - L23
      sources_out:
      - S6
      min_fault_a: 454.67708016315026
      sGroup: 2
    - lines_out: []
      sources_out:
      - S6
      min_fault_a: 452.33110755705377
      sGroup: 2
    - lines_out:
      - L79
      sources_out:
      - S6
      min_fault_a: 443.8532962343781
      sGroup: 3
    - lines_out:
      - L611
      sources_out:
      - S1
      min_fault_a: 443.30393027096204
      sGroup: 3
    - lines_out:
      - L45
      sources_out:
      - S6
      min_fault_a: 442.58510981107713
      sGroup: 3
    - lines_out:
      - L910
      sources_out:
      - S2
      min_fault_a: 439.2056625289051
      sGroup: 3
    - lines_out:
      - L612
      sources_out:
      - S1
      min_fault_a: 438.87305513165734
      sGroup: 3
    - lines_out:
      - L612
      sources_out:
      - S8
      min_fault_a: 437.90980855363426
      sGroup: 3
    - lines_out:
      - L56
      sources_out: []
      min_fault_a: 434.15133247761185
      sGroup: 3
    - lines_out:
      - L612
      sources_out: []
      min_fault_a: 431.7661061885953
      sGroup: 3
    - lines_out:
      - L1213
      sources_out:
      - S1
      min_fault_a: 430.5648036294485
      sGroup: 3
    - lines_out:
      - L1213
      sources_out:
      - S8
      min_fault_a: 430.3510583156516
      sGroup: 3
    - lines_out:
      - L56
      sources_out:
      - S1
      min_fault_a: 430.1717412073061
      sGroup: 3
    - lines_out:
      - L15
      sources_out:
      - S6
      min_fault_a: 429.5995634346928
      sGroup: 3
    - lines_out:
      - L12
      sources_out:
      - S6
      min_fault_a: 426.8748260611378
      sGroup: 3
    - lines_out:
      - L1011
      sources_out:
      - S2
      min_fault_a: 426.2722414175677
      sGroup: 3
    - lines_out:
      - L25
      sources_out:
      - S8
      min_fault_a: 424.6479800132838
      sGroup: 3
    - lines_out:
      - L1213
      sources_out: []
      min_fault_a: 423.2077633534989
      sGroup: 3
    - lines_out:
      - L611
      sources_out:
      - S2
      min_fault_a: 422.41077096166356
      sGroup: 3
    - lines_out:
      - L910
      sources_out:
      - S3
      min_fault_a: 420.5553331190974
      sGroup: 3
    - lines_out:
      - L45
      sources_out:
      - S1
      min_fault_a: 418.01852112509886
      sGroup: 3
    - lines_out:
      - L47
      sources_out: []
      min_fault_a: 415.85420565619177
      sGroup: 3
    - lines_out:
      - L612
      sources_out:
      - S2
      min_fault_a: 415.08096318002396
      sGroup: 3
    - lines_out:
      - L56
      sources_out:
      - S2
      min_fault_a: 414.644638373237
      sGroup: 3
    - lines_out:
      - L24
      sources_out:
      - S6
      min_fault_a: 411.5436684998148
      sGroup: 3
    - lines_out:
      - L45
      sources_out: []
      min_fault_a: 410.79413618706303
      sGroup: 3
    - lines_out:
      - L34
      sources_out:
      - S6
      min_fault_a: 409.5339896526262
      sGroup: 3
    - lines_out:
      - L23
      sources_out:
      - S1
      min_fault_a: 409.51181851113296
      sGroup: 3
    - lines_out:
      - L25
      sources_out:
      - S1
      min_fault_a: 409.13086836807724
      sGroup: 3
    - lines_out:
      - L1011
      sources_out:
      - S3
      min_fault_a: 408.0798147311469
      sGroup: 3
    - lines_out:
      - L23
      sources_out:
      - S8
      min_fault_a: 407.8866768970772
      sGroup: 3
    - lines_out:
      - L12
      sources_out:
      - S1
      min_fault_a: 407.2007445824801
      sGroup: 3
    - lines_out:
      - L15
      sources_out:
      - S1
      min_fault_a: 407.19765599402604
      sGroup: 3
    - lines_out: []
      sources_out:
      - S8
      min_fault_a: 407.1210998836831
      sGroup: 3
    - lines_out:
      - L78
      sources_out: []
      min_fault_a: 407.1210838789925
      sGroup: 3
    - lines_out:
      - L78
      sources_out:
      - S8
      min_fault_a: 407.12108387898945
      sGroup: 3
    - lines_out:
      - L1213
      sources_out:
      - S2
      min_fault_a: 406.4844204526128
      sGroup: 3
    - lines_out: []
      sources_out:
      - S1
      min_fault_a: 406.45659093046186
      sGroup: 3
    - lines_out:
      - L12
      sources_out: []
      min_fault_a: 405.95504380217153
      sGroup: 3
    - lines_out:
      - L47
      sources_out:
      - S1
      min_fault_a: 405.2629343431203
      sGroup: 3
    - lines_out:
      - L23
      sources_out: []
      min_fault_a: 404.6771161332508
      sGroup: 3
    - lines_out:
      - L25
      sources_out: []
      min_fault_a: 403.12517087452056
      sGroup: 3
    - lines_out:
      - L612
      sources_out:
      - S3
      min_fault_a: 402.9922280860955
      sGroup: 3
    - lines_out:
      - L47
      sources_out:
      - S2
      min_fault_a: 401.6713159527168
      sGroup: 3
    - lines_out: []
      sources_out: []
      min_fault_a: 399.9664678041202
      sGroup: 3
    - lines_out:
      - L611
      sources_out:
      - S3
      min_fault_a: 398.73203591176986
      sGroup: 3
    - lines_out:
      - L56
      sources_out:
      - S3
      min_fault_a: 396.1082489410522
      sGroup: 4
    - lines_out:
      - L45
      sources_out:
      - S8
      min_fault_a: 394.6388313558213
      sGroup: 4
    - lines_out:
      - L1213
      sources_out:
      - S3
      min_fault_a: 394.3613683005857
      sGroup: 4
    - lines_out:
      - L49
      sources_out:
      - S6
      min_fault_a: 394.35850670618106
      sGroup: 4
    - lines_out:
      - L15
      sources_out: []
      min_fault_a: 394.06509953162
      sGroup: 4
    - lines_out:
      - L24
      sources_out:
      - S1
      min_fault_a: 390.528737420573
      sGroup: 4
    - lines_out:
      - L45
      sources_out:
      - S2
      min_fault_a: 390.1932031452814
      sGroup: 4
    - lines_out:
      - L23
      sources_out:
      - S2
      min_fault_a: 389.2129597952318
      sGroup: 4
    - lines_out:
      - L25
      sources_out:
      - S2
      min_fault_a: 385.78978036311634
      sGroup: 4
    - lines_out:
      - L47
      sources_out:
      - S3
      min_fault_a: 385.66073488630946
      sGroup: 4
    - lines_out:
      - L12
      sources_out:
      - S8
      min_fault_a: 384.39929465334603
      sGroup: 4
    - lines_out: []
      sources_out:
      - S2
      min_fault_a: 384.07154696443286
      sGroup: 4
    - lines_out:
      - L24
      sources_out: []
      min_fault_a: 382.5590301076356
      sGroup: 4
    - lines_out:
      - L34
      sources_out:
      - S1
      min_fault_a: 382.5069577853267
      sGroup: 4
    - lines_out:
      - L78
      sources_out:
      - S2
      min_fault_a: 382.33794567677006
      sGroup: 4
    - lines_out:
      - L15
      sources_out:
      - S2
      min_fault_a: 377.9174797654577
      sGroup: 4
    - lines_out:
      - L79
      sources_out: []
      min_fault_a: 376.61060624661104
      sGroup: 4
    - lines_out:
      - L34
      sources_out: []
      min_fault_a: 376.487630539351
      sGroup: 4
    - lines_out:
      - L24
      sources_out:
      - S2
      min_fault_a: 374.50354935102473
      sGroup: 4
    - lines_out:
      - L12
      sources_out:
      - S2
      min_fault_a: 373.8942886796242
      sGroup: 4
    - lines_out:
      - L25
      sources_out:
      - S3
      min_fault_a: 373.0468942866411
      sGroup: 4
    - lines_out: []
      sources_out:
      - S3
      min_fault_a: 371.7552238245468
      sGroup: 4
    - lines_out:
      - L45
      sources_out:
      - S3
      min_fault_a: 369.4585386599414
      sGroup: 4
    - lines_out:
      - L47
      sources_out:
      - S8
      min_fault_a: 369.45571273608806
      sGroup: 4
    - lines_out:
      - L15
      sources_out:
      - S3
      min_fault_a: 365.65441750511985
      sGroup: 4
    - lines_out:
      - L15
      sources_out:
      - S8
      min_fault_a: 364.8078686227151
      sGroup: 4
    - lines_out:
      - L34
      sources_out:
      - S3
      min_fault_a: 363.68508779944847
      sGroup: 4
    - lines_out:
      - L23
      sources_out:
      - S3
      min_fault_a: 363.55897300272994
      sGroup: 4
    - lines_out:
      - L49
      sources_out:
      - S1
      min_fault_a: 363.45422809998894
      sGroup: 4
    - lines_out:
      - L34
      sources_out:
      - S2
      min_fault_a: 362.27302296340196
      sGroup: 4
    - lines_out:
      - L79
      sources_out:
      - S2
      min_fault_a: 362.1101812739411
      sGroup: 4
    - lines_out:
      - L12
      sources_out:
      - S3
      min_fault_a: 360.96796875698254
      sGroup: 4
    - lines_out:
      - L24
      sources_out:
      - S8
      min_fault_a: 356.74638848194274
      sGroup: 4
    - lines_out:
      - L49
      sources_out: []
      min_fault_a: 355.2153753265303
      sGroup: 4
    - lines_out:
      - L49
      sources_out:
      - S8
      min_fault_a: 353.6257720667544
      sGroup: 4
    - lines_out:
      - L24
      sources_out:
      - S3
      min_fault_a: 352.0858212697443
      sGroup: 4
    - lines_out:
      - L34
      sources_out:
      - S8
      min_fault_a: 350.5987685532071
      sGroup: 4
    - lines_out:
      - L79
      sources_out:
      - S8
      min_fault_a: 345.4934127535782
      sGroup: 4
    - lines_out:
      - L79
      sources_out:
      - S1
      min_fault_a: 344.7768336047273
      sGroup: 4
    - lines_out:
      - L49
      sources_out:
      - S2
      min_fault_a: 343.3495067898686
      sGroup: 4
    - lines_out:
      - L79
      sources_out:
      - S3
      min_fault_a: 339.18493516668303
      sGroup: 5
    - lines_out:
      - L78
      sources_out:
      - S1
      min_fault_a: 338.5690294586008
      sGroup: 5
    - lines_out:
      - L78
      sources_out:
      - S3
      min_fault_a: 337.9580193885873
      sGroup: 5
    - lines_out:
      - L49
      sources_out:
      - S3
      min_fault_a: 333.073533138861
      sGroup: 5
  R149:
    relay: R149
    width_a: 45.0
    groups:
    - sGroup: 1
      lower_a: 445.50372797718717
      upper_a: 490.50372797718717
      StrVal: 368.7695991532994
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 2
      lower_a: 400.50372797718717
      upper_a: 445.50372797718717
      StrVal: 368.7695991532994
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 3
      lower_a: 355.50372797718717
      upper_a: 400.50372797718717
      StrVal: 355.50372797718717
      TmMult: 0.025
      curve: standard inverse/IEC
    selection:
    - lines_out:
      - L611
      sources_out:
      - S8
      min_fault_a: 490.50372797718717
      sGroup: 1
    - lines_out:
      - L611
      sources_out:
      - S3
      min_fault_a: 485.72558312196753
      sGroup: 1
    - lines_out:
      - L611
      sources_out:
      - S1
      min_fault_a: 479.17552119133586
      sGroup: 1
    - lines_out:
      - L611
      sources_out:
      - S2
      min_fault_a: 472.26824638479246
      sGroup: 1
    - lines_out:
      - L611
      sources_out: []
      min_fault_a: 470.74769744772084
      sGroup: 1
    - lines_out:
      - L1011
      sources_out:
      - S8
      min_fault_a: 460.11926121792203
      sGroup: 1
    - lines_out:
      - L1011
      sources_out:
      - S3
      min_fault_a: 454.6125092887639
      sGroup: 1
    - lines_out:
      - L1011
      sources_out:
      - S1
      min_fault_a: 447.10237308141654
      sGroup: 1
    - lines_out:
      - L1011
      sources_out:
      - S2
      min_fault_a: 441.2102622428961
      sGroup: 2
    - lines_out:
      - L1011
      sources_out: []
      min_fault_a: 440.54042384137426
      sGroup: 2
    - lines_out:
      - L910
      sources_out:
      - S8
      min_fault_a: 417.44442168254955
      sGroup: 2
    - lines_out:
      - L910
      sources_out:
      - S3
      min_fault_a: 411.6581589938377
      sGroup: 2
    - lines_out:
      - L910
      sources_out:
      - S1
      min_fault_a: 403.41094160048635
      sGroup: 2
    - lines_out:
      - L910
      sources_out: []
      min_fault_a: 398.44558266557004
      sGroup: 3
    - lines_out:
      - L910
      sources_out:
      - S2
      min_fault_a: 396.79367891531166
      sGroup: 3
  R15:
    relay: R15
    width_a: 115.0
    groups:
    - sGroup: 1
      lower_a: 1084.0707848914583
      upper_a: 1199.0707848914583
      StrVal: 542.0353924457291
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 2
      lower_a: 969.0707848914583
      upper_a: 1084.0707848914583
      StrVal: 485.7758230803534
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 3
      lower_a: 854.0707848914583
      upper_a: 969.0707848914583
      StrVal: 485.7758230803534
      TmMult: 0.025
      curve: standard inverse/IEC
    selection:
    - lines_out:
      - L12
      sources_out:
      - S6
      min_fault_a: 1199.0707848914583
      sGroup: 1
    - lines_out:
      - L25
      sources_out:
      - S6
      min_fault_a: 1166.6333076640149
      sGroup: 1
    - lines_out:
      - L12
      sources_out:
      - S3
      min_fault_a: 1146.1224284404452
      sGroup: 1
    - lines_out:
      - L45
      sources_out:
      - S6
      min_fault_a: 1114.0062690353893
      sGroup: 1
    - lines_out:
      - L78
      sources_out:
      - S6
      min_fault_a: 1112.7876344463264
      sGroup: 1
    - lines_out:
      - L34
      sources_out:
      - S6
      min_fault_a: 1109.8897257908122
      sGroup: 1
    - lines_out:
      - L12
      sources_out:
      - S2
      min_fault_a: 1101.1559163356353
      sGroup: 1
    - lines_out:
      - L24
      sources_out:
      - S6
      min_fault_a: 1100.6670642958873
      sGroup: 1
    - lines_out:
      - L79
      sources_out:
      - S6
      min_fault_a: 1094.950364172771
      sGroup: 1
    - lines_out:
      - L914
      sources_out:
      - S6
      min_fault_a: 1092.0145917413654
      sGroup: 1
    - lines_out:
      - L910
      sources_out:
      - S6
      min_fault_a: 1091.5052912127858
      sGroup: 1
    - lines_out:
      - L1314
      sources_out:
      - S6
      min_fault_a: 1089.7825881753586
      sGroup: 1
    - lines_out:
      - L1011
      sources_out:
      - S6
      min_fault_a: 1089.2494638867793
      sGroup: 1
    - lines_out:
      - L49
      sources_out:
      - S6
      min_fault_a: 1088.6070415378429
      sGroup: 1
    - lines_out:
      - L1213
      sources_out:
      - S6
      min_fault_a: 1086.8438243793623
      sGroup: 1
    - lines_out: []
      sources_out:
      - S6
      min_fault_a: 1086.5351509012692
      sGroup: 1
    - lines_out:
      - L613
      sources_out:
      - S6
      min_fault_a: 1086.0948472543039
      sGroup: 1
    - lines_out:
      - L612
      sources_out:
      - S6
      min_fault_a: 1085.8963464440774
      sGroup: 1
    - lines_out:
      - L25
      sources_out:
      - S3
      min_fault_a: 1085.5707176801372
      sGroup: 1
    - lines_out:
      - L47
      sources_out:
      - S6
      min_fault_a: 1085.1182401201936
      sGroup: 1
    - lines_out:
      - L611
      sources_out:
      - S6
      min_fault_a: 1084.984225488009
      sGroup: 1
    - lines_out:
      - L23
      sources_out:
      - S6
      min_fault_a: 1071.4208761324887
      sGroup: 2
    - lines_out:
      - L56
      sources_out:
      - S6
      min_fault_a: 1068.3645479843117
      sGroup: 2
    - lines_out:
      - L78
      sources_out:
      - S2
      min_fault_a: 1061.532776237224
      sGroup: 2
    - lines_out:
      - L78
      sources_out:
      - S3
      min_fault_a: 1060.7911480370265
      sGroup: 2
    - lines_out:
      - L25
      sources_out:
      - S8
      min_fault_a: 1056.701784058791
      sGroup: 2
    - lines_out:
      - L45
      sources_out:
      - S3
      min_fault_a: 1053.5043442777262
      sGroup: 2
    - lines_out:
      - L25
      sources_out:
      - S2
      min_fault_a: 1050.9367690076217
      sGroup: 2
    - lines_out:
      - L12
      sources_out:
      - S8
      min_fault_a: 1045.0957777724043
      sGroup: 2
    - lines_out:
      - L24
      sources_out:
      - S3
      min_fault_a: 1039.337916153235
      sGroup: 2
    - lines_out:
      - L34
      sources_out:
      - S2
      min_fault_a: 1038.4320653154825
      sGroup: 2
    - lines_out:
      - L23
      sources_out:
      - S3
      min_fault_a: 1038.3438901972627
      sGroup: 2
    - lines_out:
      - L56
      sources_out:
      - S3
      min_fault_a: 1037.6568339662597
      sGroup: 2
    - lines_out:
      - L79
      sources_out:
      - S3
      min_fault_a: 1036.8620682213448
      sGroup: 2
    - lines_out:
      - L910
      sources_out:
      - S3
      min_fault_a: 1034.2445363913312
      sGroup: 2
    - lines_out:
      - L914
      sources_out:
      - S3
      min_fault_a: 1033.961383724476
      sGroup: 2
    - lines_out:
      - L45
      sources_out:
      - S2
      min_fault_a: 1033.8422946803291
      sGroup: 2
    - lines_out: []
      sources_out:
      - S3
      min_fault_a: 1033.781405985541
      sGroup: 2
    - lines_out:
      - L1213
      sources_out:
      - S3
      min_fault_a: 1033.7403503125856
      sGroup: 2
    - lines_out:
      - L34
      sources_out:
      - S3
      min_fault_a: 1032.8309855015502
      sGroup: 2
    - lines_out:
      - L612
      sources_out:
      - S3
      min_fault_a: 1032.8180553631357
      sGroup: 2
    - lines_out:
      - L613
      sources_out:
      - S3
      min_fault_a: 1032.377377435599
      sGroup: 2
    - lines_out:
      - L1011
      sources_out:
      - S3
      min_fault_a: 1032.3506649835485
      sGroup: 2
    - lines_out:
      - L49
      sources_out:
      - S3
      min_fault_a: 1032.212740006121
      sGroup: 2
    - lines_out:
      - L1314
      sources_out:
      - S3
      min_fault_a: 1032.03400756235
      sGroup: 2
    - lines_out:
      - L611
      sources_out:
      - S3
      min_fault_a: 1028.533318609181
      sGroup: 2
    - lines_out:
      - L56
      sources_out:
      - S2
      min_fault_a: 1027.4061136447488
      sGroup: 2
    - lines_out:
      - L24
      sources_out:
      - S2
      min_fault_a: 1026.9940977544381
      sGroup: 2
    - lines_out:
      - L47
      sources_out:
      - S3
      min_fault_a: 1026.410900997232
      sGroup: 2
    - lines_out:
      - L34
      sources_out:
      - S8
      min_fault_a: 1025.9060651376242
      sGroup: 2
    - lines_out:
      - L79
      sources_out:
      - S2
      min_fault_a: 1025.4224213513944
      sGroup: 2
    - lines_out:
      - L910
      sources_out:
      - S2
      min_fault_a: 1023.3046931001086
      sGroup: 2
    - lines_out:
      - L914
      sources_out:
      - S2
      min_fault_a: 1022.9514055809817
      sGroup: 2
    - lines_out: []
      sources_out:
      - S2
      min_fault_a: 1022.2690298004854
      sGroup: 2
    - lines_out:
      - L1213
      sources_out:
      - S2
      min_fault_a: 1022.1794110164042
      sGroup: 2
    - lines_out:
      - L49
      sources_out:
      - S2
      min_fault_a: 1022.0272184948935
      sGroup: 2
    - lines_out:
      - L612
      sources_out:
      - S2
      min_fault_a: 1021.212903491951
      sGroup: 2
    - lines_out:
      - L1011
      sources_out:
      - S2
      min_fault_a: 1020.8732357315895
      sGroup: 2
    - lines_out:
      - L613
      sources_out:
      - S2
      min_fault_a: 1020.6408405222352
      sGroup: 2
    - lines_out:
      - L1314
      sources_out:
      - S2
      min_fault_a: 1020.5795094988356
      sGroup: 2
    - lines_out:
      - L45
      sources_out:
      - S8
      min_fault_a: 1019.4560589434789
      sGroup: 2
    - lines_out:
      - L47
      sources_out:
      - S2
      min_fault_a: 1018.3772388837386
      sGroup: 2
    - lines_out:
      - L24
      sources_out:
      - S8
      min_fault_a: 1018.0824888947614
      sGroup: 2
    - lines_out:
      - L611
      sources_out:
      - S2
      min_fault_a: 1016.7500175909582
      sGroup: 2
    - lines_out:
      - L23
      sources_out:
      - S2
      min_fault_a: 1016.2751154631819
      sGroup: 2
    - lines_out:
      - L79
      sources_out:
      - S8
      min_fault_a: 1009.2294424761204
      sGroup: 2
    - lines_out:
      - L25
      sources_out: []
      min_fault_a: 1008.3720162447423
      sGroup: 2
    - lines_out:
      - L910
      sources_out:
      - S8
      min_fault_a: 1008.2946487080477
      sGroup: 2
    - lines_out:
      - L56
      sources_out:
      - S8
      min_fault_a: 1008.2252584175967
      sGroup: 2
    - lines_out:
      - L49
      sources_out:
      - S8
      min_fault_a: 1008.1520087333382
      sGroup: 2
    - lines_out:
      - L914
      sources_out:
      - S8
      min_fault_a: 1007.8647227209034
      sGroup: 2
    - lines_out: []
      sources_out:
      - S8
      min_fault_a: 1007.6063450864515
      sGroup: 2
    - lines_out:
      - L78
      sources_out:
      - S8
      min_fault_a: 1007.606327534821
      sGroup: 2
    - lines_out:
      - L78
      sources_out: []
      min_fault_a: 1007.6063275348151
      sGroup: 2
    - lines_out:
      - L47
      sources_out:
      - S8
      min_fault_a: 1007.4642745671218
      sGroup: 2
    - lines_out:
      - L1213
      sources_out:
      - S8
      min_fault_a: 1007.4530031098419
      sGroup: 2
    - lines_out:
      - L612
      sources_out:
      - S8
      min_fault_a: 1006.481416330522
      sGroup: 2
    - lines_out:
      - L613
      sources_out:
      - S8
      min_fault_a: 1005.8275343986782
      sGroup: 2
    - lines_out:
      - L1011
      sources_out:
      - S8
      min_fault_a: 1005.814754590652
      sGroup: 2
    - lines_out:
      - L1314
      sources_out:
      - S8
      min_fault_a: 1005.4557529708163
      sGroup: 2
    - lines_out:
      - L611
      sources_out:
      - S8
      min_fault_a: 1001.7046758195144
      sGroup: 2
    - lines_out:
      - L23
      sources_out:
      - S8
      min_fault_a: 998.9540614135959
      sGroup: 2
    - lines_out:
      - L45
      sources_out: []
      min_fault_a: 978.2873152234338
      sGroup: 2
    - lines_out:
      - L34
      sources_out: []
      min_fault_a: 977.0026464014691
      sGroup: 2
    - lines_out:
      - L24
      sources_out: []
      min_fault_a: 967.8472103539532
      sGroup: 3
    - lines_out:
      - L56
      sources_out: []
      min_fault_a: 967.031720313642
      sGroup: 3
    - lines_out:
      - L79
      sources_out: []
      min_fault_a: 965.679212305158
      sGroup: 3
    - lines_out:
      - L910
      sources_out: []
      min_fault_a: 963.7204369894612
      sGroup: 3
    - lines_out:
      - L914
      sources_out: []
      min_fault_a: 963.3776363634668
      sGroup: 3
    - lines_out:
      - L49
      sources_out: []
      min_fault_a: 962.7346936789273
      sGroup: 3
    - lines_out: []
      sources_out: []
      min_fault_a: 962.3888529095055
      sGroup: 3
    - lines_out:
      - L1213
      sources_out: []
      min_fault_a: 962.2788278030015
      sGroup: 3
    - lines_out:
      - L612
      sources_out: []
      min_fault_a: 961.3083848220199
      sGroup: 3
    - lines_out:
      - L1011
      sources_out: []
      min_fault_a: 961.0712227321762
      sGroup: 3
    - lines_out:
      - L1314
      sources_out: []
      min_fault_a: 960.7894789111884
      sGroup: 3
    - lines_out:
      - L613
      sources_out: []
      min_fault_a: 960.7060882400295
      sGroup: 3
    - lines_out:
      - L12
      sources_out: []
      min_fault_a: 960.4978510763925
      sGroup: 3
    - lines_out:
      - L47
      sources_out: []
      min_fault_a: 960.4578483040112
      sGroup: 3
    - lines_out:
      - L611
      sources_out: []
      min_fault_a: 956.8104585342649
      sGroup: 3
    - lines_out:
      - L23
      sources_out: []
      min_fault_a: 954.4542628961781
      sGroup: 3
  R21:
    relay: R21
    width_a: 60.0
    groups:
    - sGroup: 1
      lower_a: 572.4734436376328
      upper_a: 632.4734436376328
      StrVal: 452.01674913967054
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 2
      lower_a: 512.4734436376328
      upper_a: 572.4734436376328
      StrVal: 452.01674913967054
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 3
      lower_a: 452.47344363763284
      upper_a: 512.4734436376328
      StrVal: 452.01674913967054
      TmMult: 0.025
      curve: standard inverse/IEC
    selection:
    - lines_out:
      - L15
      sources_out: []
      min_fault_a: 632.4734436376328
      sGroup: 1
    - lines_out:
      - L15
      sources_out:
      - S1
      min_fault_a: 621.3246561329499
      sGroup: 1
    - lines_out:
      - L15
      sources_out:
      - S8
      min_fault_a: 513.4713145275058
      sGroup: 2
    - lines_out:
      - L15
      sources_out:
      - S2
      min_fault_a: 484.8811076820591
      sGroup: 3
  R23:
    relay: R23
    width_a: 80.0
    groups:
    - sGroup: 1
      lower_a: 732.3014027203981
      upper_a: 812.3014027203981
      StrVal: 366.15070136019904
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 2
      lower_a: 652.3014027203981
      upper_a: 732.3014027203981
      StrVal: 326.15070136019904
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 3
      lower_a: 572.3014027203981
      upper_a: 652.3014027203981
      StrVal: 324.66787752148826
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 4
      lower_a: 492.3014027203981
      upper_a: 572.3014027203981
      StrVal: 324.66787752148826
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 5
      lower_a: 412.3014027203981
      upper_a: 492.3014027203981
      StrVal: 324.66787752148826
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 6
      lower_a: 332.3014027203981
      upper_a: 412.3014027203981
      StrVal: 324.66787752148826
      TmMult: 0.025
      curve: standard inverse/IEC
    selection:
    - lines_out:
      - L34
      sources_out:
      - S3
      min_fault_a: 812.3014027203981
      sGroup: 1
    - lines_out:
      - L24
      sources_out:
      - S3
      min_fault_a: 661.1737359260022
      sGroup: 2
    - lines_out:
      - L78
      sources_out:
      - S3
      min_fault_a: 628.2729395936844
      sGroup: 3
    - lines_out:
      - L47
      sources_out:
      - S3
      min_fault_a: 628.2422982992906
      sGroup: 3
    - lines_out:
      - L45
      sources_out:
      - S3
      min_fault_a: 625.6542357570027
      sGroup: 3
    - lines_out:
      - L611
      sources_out:
      - S3
      min_fault_a: 622.740731267599
      sGroup: 3
    - lines_out:
      - L613
      sources_out:
      - S3
      min_fault_a: 618.0899861656237
      sGroup: 3
    - lines_out: []
      sources_out:
      - S3
      min_fault_a: 617.2498167814728
      sGroup: 3
    - lines_out:
      - L612
      sources_out:
      - S3
      min_fault_a: 617.080641194144
      sGroup: 3
    - lines_out:
      - L1213
      sources_out:
      - S3
      min_fault_a: 616.8452337830951
      sGroup: 3
    - lines_out:
      - L1314
      sources_out:
      - S3
      min_fault_a: 615.4593423168409
      sGroup: 3
    - lines_out:
      - L1011
      sources_out:
      - S3
      min_fault_a: 615.3336863247687
      sGroup: 3
    - lines_out:
      - L49
      sources_out:
      - S3
      min_fault_a: 613.326198349298
      sGroup: 3
    - lines_out:
      - L79
      sources_out:
      - S3
      min_fault_a: 607.9198500005397
      sGroup: 3
    - lines_out:
      - L914
      sources_out:
      - S3
      min_fault_a: 605.1730845295652
      sGroup: 3
    - lines_out:
      - L56
      sources_out:
      - S3
      min_fault_a: 605.1293252918412
      sGroup: 3
    - lines_out:
      - L910
      sources_out:
      - S3
      min_fault_a: 603.5931115167283
      sGroup: 3
    - lines_out:
      - L34
      sources_out: []
      min_fault_a: 593.239446850068
      sGroup: 3
    - lines_out:
      - L25
      sources_out:
      - S3
      min_fault_a: 580.6248473171925
      sGroup: 3
    - lines_out:
      - L34
      sources_out:
      - S8
      min_fault_a: 580.5165283934475
      sGroup: 3
    - lines_out:
      - L15
      sources_out:
      - S3
      min_fault_a: 574.0240938726049
      sGroup: 3
    - lines_out:
      - L34
      sources_out:
      - S6
      min_fault_a: 569.1802414602514
      sGroup: 4
    - lines_out:
      - L34
      sources_out:
      - S2
      min_fault_a: 561.7819298713744
      sGroup: 4
    - lines_out:
      - L24
      sources_out:
      - S6
      min_fault_a: 558.2672093003373
      sGroup: 4
    - lines_out:
      - L24
      sources_out:
      - S2
      min_fault_a: 549.7940567982406
      sGroup: 4
    - lines_out:
      - L611
      sources_out:
      - S2
      min_fault_a: 548.1631716009341
      sGroup: 4
    - lines_out:
      - L45
      sources_out:
      - S2
      min_fault_a: 547.4663316958807
      sGroup: 4
    - lines_out:
      - L1314
      sources_out:
      - S2
      min_fault_a: 544.0219568553822
      sGroup: 4
    - lines_out:
      - L613
      sources_out:
      - S2
      min_fault_a: 543.7337442520615
      sGroup: 4
    - lines_out:
      - L1011
      sources_out:
      - S2
      min_fault_a: 543.6903697917011
      sGroup: 4
    - lines_out:
      - L24
      sources_out:
      - S8
      min_fault_a: 542.7032593629027
      sGroup: 4
    - lines_out:
      - L612
      sources_out:
      - S2
      min_fault_a: 542.6014146392557
      sGroup: 4
    - lines_out:
      - L1213
      sources_out:
      - S2
      min_fault_a: 542.1746460239226
      sGroup: 4
    - lines_out: []
      sources_out:
      - S2
      min_fault_a: 542.0242918154679
      sGroup: 4
    - lines_out:
      - L914
      sources_out:
      - S2
      min_fault_a: 538.3495699259
      sGroup: 4
    - lines_out:
      - L910
      sources_out:
      - S2
      min_fault_a: 537.217464682335
      sGroup: 4
    - lines_out:
      - L49
      sources_out:
      - S2
      min_fault_a: 534.7582623756858
      sGroup: 4
    - lines_out:
      - L56
      sources_out:
      - S2
      min_fault_a: 534.4361879872176
      sGroup: 4
    - lines_out:
      - L78
      sources_out:
      - S2
      min_fault_a: 532.4704560052123
      sGroup: 4
    - lines_out:
      - L24
      sources_out: []
      min_fault_a: 530.8686590852199
      sGroup: 4
    - lines_out:
      - L47
      sources_out:
      - S2
      min_fault_a: 527.6574654648981
      sGroup: 4
    - lines_out:
      - L611
      sources_out:
      - S8
      min_fault_a: 515.117700431943
      sGroup: 4
    - lines_out:
      - L45
      sources_out:
      - S8
      min_fault_a: 514.0293620962426
      sGroup: 4
    - lines_out:
      - L47
      sources_out:
      - S8
      min_fault_a: 510.1616773146693
      sGroup: 4
    - lines_out:
      - L1314
      sources_out:
      - S8
      min_fault_a: 509.8199033695358
      sGroup: 4
    - lines_out:
      - L1011
      sources_out:
      - S8
      min_fault_a: 509.4709213057288
      sGroup: 4
    - lines_out:
      - L613
      sources_out:
      - S8
      min_fault_a: 509.02207362646107
      sGroup: 4
    - lines_out:
      - L47
      sources_out:
      - S6
      min_fault_a: 508.2162487985225
      sGroup: 4
    - lines_out:
      - L78
      sources_out:
      - S6
      min_fault_a: 507.74725106483663
      sGroup: 4
    - lines_out:
      - L79
      sources_out:
      - S2
      min_fault_a: 507.3261279963085
      sGroup: 4
    - lines_out:
      - L1213
      sources_out:
      - S8
      min_fault_a: 507.0048196962331
      sGroup: 4
    - lines_out:
      - L56
      sources_out:
      - S6
      min_fault_a: 506.8605939127582
      sGroup: 4
    - lines_out:
      - L612
      sources_out:
      - S8
      min_fault_a: 506.80198024535713
      sGroup: 4
    - lines_out: []
      sources_out:
      - S8
      min_fault_a: 506.69708752880103
      sGroup: 4
    - lines_out:
      - L78
      sources_out:
      - S8
      min_fault_a: 506.69707450209944
      sGroup: 4
    - lines_out:
      - L78
      sources_out: []
      min_fault_a: 506.69707450209773
      sGroup: 4
    - lines_out:
      - L47
      sources_out: []
      min_fault_a: 506.28779379638854
      sGroup: 4
    - lines_out:
      - L15
      sources_out:
      - S2
      min_fault_a: 504.2500747729968
      sGroup: 4
    - lines_out:
      - L611
      sources_out: []
      min_fault_a: 502.3880842303348
      sGroup: 4
    - lines_out:
      - L56
      sources_out:
      - S8
      min_fault_a: 501.829067748197
      sGroup: 4
    - lines_out:
      - L49
      sources_out:
      - S8
      min_fault_a: 501.4929875889706
      sGroup: 4
    - lines_out:
      - L45
      sources_out:
      - S6
      min_fault_a: 500.64661481655054
      sGroup: 4
    - lines_out:
      - L914
      sources_out:
      - S8
      min_fault_a: 500.02458214812617
      sGroup: 4
    - lines_out:
      - L613
      sources_out: []
      min_fault_a: 498.62344662472725
      sGroup: 4
    - lines_out:
      - L910
      sources_out:
      - S8
      min_fault_a: 497.9500344888375
      sGroup: 4
    - lines_out:
      - L612
      sources_out: []
      min_fault_a: 497.81538802111925
      sGroup: 4
    - lines_out: []
      sources_out: []
      min_fault_a: 497.72492338787464
      sGroup: 4
    - lines_out:
      - L1213
      sources_out: []
      min_fault_a: 497.43621997609307
      sGroup: 4
    - lines_out:
      - L45
      sources_out: []
      min_fault_a: 497.2070667283966
      sGroup: 4
    - lines_out:
      - L1011
      sources_out: []
      min_fault_a: 494.8080192094475
      sGroup: 4
    - lines_out:
      - L1314
      sources_out: []
      min_fault_a: 494.5124097510646
      sGroup: 4
    - lines_out:
      - L25
      sources_out:
      - S2
      min_fault_a: 494.2259798566565
      sGroup: 4
    - lines_out:
      - L611
      sources_out:
      - S6
      min_fault_a: 493.8415192955891
      sGroup: 4
    - lines_out:
      - L49
      sources_out: []
      min_fault_a: 493.7711961530911
      sGroup: 4
    - lines_out:
      - L79
      sources_out:
      - S8
      min_fault_a: 493.03847348185
      sGroup: 4
    - lines_out:
      - L613
      sources_out:
      - S6
      min_fault_a: 492.7537142905495
      sGroup: 4
    - lines_out: []
      sources_out:
      - S6
      min_fault_a: 491.8558003727583
      sGroup: 5
    - lines_out:
      - L612
      sources_out:
      - S6
      min_fault_a: 491.7270950196965
      sGroup: 5
    - lines_out:
      - L1213
      sources_out:
      - S6
      min_fault_a: 491.5807524950112
      sGroup: 5
    - lines_out:
      - L1011
      sources_out:
      - S6
      min_fault_a: 490.8088906419095
      sGroup: 5
    - lines_out:
      - L1314
      sources_out:
      - S6
      min_fault_a: 490.52267821613884
      sGroup: 5
    - lines_out:
      - L79
      sources_out:
      - S6
      min_fault_a: 487.1053146731654
      sGroup: 5
    - lines_out:
      - L79
      sources_out: []
      min_fault_a: 486.69628101602035
      sGroup: 5
    - lines_out:
      - L49
      sources_out:
      - S6
      min_fault_a: 484.36433832024267
      sGroup: 5
    - lines_out:
      - L914
      sources_out: []
      min_fault_a: 483.9310556804549
      sGroup: 5
    - lines_out:
      - L914
      sources_out:
      - S6
      min_fault_a: 482.72978892988647
      sGroup: 5
    - lines_out:
      - L56
      sources_out: []
      min_fault_a: 482.6036113130002
      sGroup: 5
    - lines_out:
      - L910
      sources_out: []
      min_fault_a: 482.2828553918365
      sGroup: 5
    - lines_out:
      - L910
      sources_out:
      - S6
      min_fault_a: 481.6321578473654
      sGroup: 5
    - lines_out:
      - L25
      sources_out: []
      min_fault_a: 476.0247106250785
      sGroup: 5
    - lines_out:
      - L25
      sources_out:
      - S8
      min_fault_a: 468.4090433335682
      sGroup: 5
    - lines_out:
      - L25
      sources_out:
      - S6
      min_fault_a: 467.1823055348516
      sGroup: 5
    - lines_out:
      - L15
      sources_out:
      - S8
      min_fault_a: 463.5263984878838
      sGroup: 5
    - lines_out:
      - L15
      sources_out: []
      min_fault_a: 452.5868995018791
      sGroup: 5
    - lines_out:
      - L15
      sources_out:
      - S6
      min_fault_a: 452.2605269956186
      sGroup: 5
    - lines_out:
      - L12
      sources_out:
      - S3
      min_fault_a: 391.25492347119
      sGroup: 6
    - lines_out:
      - L12
      sources_out:
      - S2
      min_fault_a: 356.6924699420486
      sGroup: 6
    - lines_out:
      - L34
      sources_out:
      - S1
      min_fault_a: 353.69897317123304
      sGroup: 6
  R24:
    relay: R24
    width_a: 60.0
    groups:
    - sGroup: 1
      lower_a: 582.15893375401
      upper_a: 642.15893375401
      StrVal: 385.03396558088906
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 2
      lower_a: 522.15893375401
      upper_a: 582.15893375401
      StrVal: 385.03396558088906
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 3
      lower_a: 462.15893375401004
      upper_a: 522.15893375401
      StrVal: 385.03396558088906
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 4
      lower_a: 402.15893375401004
      upper_a: 462.15893375401004
      StrVal: 385.03396558088906
      TmMult: 0.025
      curve: standard inverse/IEC
    selection:
    - lines_out:
      - L34
      sources_out:
      - S6
      min_fault_a: 642.15893375401
      sGroup: 1
    - lines_out:
      - L34
      sources_out:
      - S8
      min_fault_a: 612.2097424238042
      sGroup: 1
    - lines_out:
      - L34
      sources_out:
      - S2
      min_fault_a: 608.6871134536385
      sGroup: 1
    - lines_out:
      - L34
      sources_out: []
      min_fault_a: 574.6547252128743
      sGroup: 2
    - lines_out:
      - L23
      sources_out:
      - S3
      min_fault_a: 561.7582015359974
      sGroup: 2
    - lines_out:
      - L45
      sources_out:
      - S6
      min_fault_a: 559.9162930869942
      sGroup: 2
    - lines_out:
      - L56
      sources_out:
      - S6
      min_fault_a: 543.7220904368301
      sGroup: 2
    - lines_out:
      - L23
      sources_out:
      - S6
      min_fault_a: 540.0957971403651
      sGroup: 2
    - lines_out:
      - L45
      sources_out:
      - S8
      min_fault_a: 535.4414597412358
      sGroup: 2
    - lines_out:
      - L78
      sources_out:
      - S6
      min_fault_a: 531.4265818155403
      sGroup: 2
    - lines_out:
      - L45
      sources_out:
      - S3
      min_fault_a: 529.141642707625
      sGroup: 2
    - lines_out:
      - L34
      sources_out:
      - S3
      min_fault_a: 515.1562606979842
      sGroup: 3
    - lines_out:
      - L23
      sources_out:
      - S8
      min_fault_a: 510.78394596549964
      sGroup: 3
    - lines_out:
      - L611
      sources_out:
      - S6
      min_fault_a: 506.6028706567808
      sGroup: 3
    - lines_out:
      - L47
      sources_out:
      - S6
      min_fault_a: 506.4796314375265
      sGroup: 3
    - lines_out:
      - L25
      sources_out:
      - S6
      min_fault_a: 506.4140531901568
      sGroup: 3
    - lines_out:
      - L45
      sources_out:
      - S2
      min_fault_a: 506.00870246242386
      sGroup: 3
    - lines_out:
      - L613
      sources_out:
      - S6
      min_fault_a: 502.6691494803217
      sGroup: 3
    - lines_out:
      - L1314
      sources_out:
      - S6
      min_fault_a: 502.3166039020284
      sGroup: 3
    - lines_out:
      - L1011
      sources_out:
      - S6
      min_fault_a: 502.0558109591565
      sGroup: 3
    - lines_out:
      - L612
      sources_out:
      - S6
      min_fault_a: 501.72476674179234
      sGroup: 3
    - lines_out:
      - L1213
      sources_out:
      - S6
      min_fault_a: 500.81607153555245
      sGroup: 3
    - lines_out: []
      sources_out:
      - S6
      min_fault_a: 500.6995631442392
      sGroup: 3
    - lines_out:
      - L914
      sources_out:
      - S6
      min_fault_a: 498.2116490424987
      sGroup: 3
    - lines_out:
      - L910
      sources_out:
      - S6
      min_fault_a: 497.5828018414329
      sGroup: 3
    - lines_out:
      - L49
      sources_out:
      - S6
      min_fault_a: 497.3168215283412
      sGroup: 3
    - lines_out:
      - L45
      sources_out: []
      min_fault_a: 495.9418998772432
      sGroup: 3
    - lines_out:
      - L79
      sources_out:
      - S6
      min_fault_a: 491.55724446389223
      sGroup: 3
    - lines_out:
      - L611
      sources_out:
      - S8
      min_fault_a: 490.45755520161623
      sGroup: 3
    - lines_out:
      - L23
      sources_out:
      - S2
      min_fault_a: 490.1689791297749
      sGroup: 3
    - lines_out:
      - L78
      sources_out:
      - S3
      min_fault_a: 487.9751954991608
      sGroup: 3
    - lines_out:
      - L1314
      sources_out:
      - S8
      min_fault_a: 486.51364215848173
      sGroup: 3
    - lines_out:
      - L15
      sources_out:
      - S6
      min_fault_a: 485.40055069462426
      sGroup: 3
    - lines_out:
      - L1011
      sources_out:
      - S8
      min_fault_a: 484.4182153727649
      sGroup: 3
    - lines_out:
      - L56
      sources_out:
      - S8
      min_fault_a: 483.67746183763114
      sGroup: 3
    - lines_out:
      - L78
      sources_out:
      - S2
      min_fault_a: 480.505406632342
      sGroup: 3
    - lines_out:
      - L613
      sources_out:
      - S8
      min_fault_a: 480.3000706355652
      sGroup: 3
    - lines_out:
      - L914
      sources_out:
      - S8
      min_fault_a: 479.5191920385628
      sGroup: 3
    - lines_out:
      - L612
      sources_out:
      - S8
      min_fault_a: 477.50969285175984
      sGroup: 3
    - lines_out:
      - L47
      sources_out:
      - S8
      min_fault_a: 476.5877988173126
      sGroup: 3
    - lines_out:
      - L1213
      sources_out:
      - S8
      min_fault_a: 476.47422967331596
      sGroup: 3
    - lines_out:
      - L910
      sources_out:
      - S8
      min_fault_a: 476.42590753722055
      sGroup: 3
    - lines_out: []
      sources_out:
      - S8
      min_fault_a: 475.7850017031053
      sGroup: 3
    - lines_out:
      - L78
      sources_out:
      - S8
      min_fault_a: 475.78498991586684
      sGroup: 3
    - lines_out:
      - L78
      sources_out: []
      min_fault_a: 475.78498991586207
      sGroup: 3
    - lines_out:
      - L49
      sources_out:
      - S8
      min_fault_a: 475.49866932774114
      sGroup: 3
    - lines_out:
      - L23
      sources_out: []
      min_fault_a: 473.6004333067476
      sGroup: 3
    - lines_out:
      - L611
      sources_out:
      - S3
      min_fault_a: 472.8935883934875
      sGroup: 3
    - lines_out:
      - L79
      sources_out:
      - S8
      min_fault_a: 472.0115101721096
      sGroup: 3
    - lines_out:
      - L1314
      sources_out:
      - S3
      min_fault_a: 469.60755383437834
      sGroup: 3
    - lines_out:
      - L47
      sources_out:
      - S3
      min_fault_a: 469.3556808962494
      sGroup: 3
    - lines_out:
      - L25
      sources_out:
      - S8
      min_fault_a: 468.3002447433818
      sGroup: 3
    - lines_out:
      - L1011
      sources_out:
      - S3
      min_fault_a: 467.32112736133246
      sGroup: 3
    - lines_out:
      - L611
      sources_out:
      - S2
      min_fault_a: 465.16452094056115
      sGroup: 3
    - lines_out:
      - L56
      sources_out:
      - S3
      min_fault_a: 463.0950193603014
      sGroup: 3
    - lines_out:
      - L914
      sources_out:
      - S3
      min_fault_a: 462.53709296947426
      sGroup: 3
    - lines_out:
      - L613
      sources_out:
      - S3
      min_fault_a: 462.48843899924645
      sGroup: 3
    - lines_out:
      - L1314
      sources_out:
      - S2
      min_fault_a: 461.53839491836766
      sGroup: 4
    - lines_out:
      - L49
      sources_out:
      - S3
      min_fault_a: 460.83986825651294
      sGroup: 4
    - lines_out:
      - L47
      sources_out:
      - S2
      min_fault_a: 460.8255686822775
      sGroup: 4
    - lines_out:
      - L611
      sources_out: []
      min_fault_a: 460.02123965612594
      sGroup: 4
    - lines_out:
      - L1011
      sources_out:
      - S2
      min_fault_a: 459.5588807570687
      sGroup: 4
    - lines_out:
      - L612
      sources_out:
      - S3
      min_fault_a: 459.344146165638
      sGroup: 4
    - lines_out:
      - L910
      sources_out:
      - S3
      min_fault_a: 459.0972061555169
      sGroup: 4
    - lines_out:
      - L1213
      sources_out:
      - S3
      min_fault_a: 458.40175785827785
      sGroup: 4
    - lines_out: []
      sources_out:
      - S3
      min_fault_a: 457.6046368957668
      sGroup: 4
    - lines_out:
      - L1314
      sources_out: []
      min_fault_a: 455.9224306767031
      sGroup: 4
    - lines_out:
      - L613
      sources_out:
      - S2
      min_fault_a: 455.43602169655975
      sGroup: 4
    - lines_out:
      - L47
      sources_out: []
      min_fault_a: 455.3375182615456
      sGroup: 4
    - lines_out:
      - L914
      sources_out:
      - S2
      min_fault_a: 454.60352935453886
      sGroup: 4
    - lines_out:
      - L56
      sources_out:
      - S2
      min_fault_a: 454.4952686251389
      sGroup: 4
    - lines_out:
      - L1011
      sources_out: []
      min_fault_a: 454.0847566031342
      sGroup: 4
    - lines_out:
      - L49
      sources_out:
      - S2
      min_fault_a: 453.08590281090176
      sGroup: 4
    - lines_out:
      - L612
      sources_out:
      - S2
      min_fault_a: 452.52669127990066
      sGroup: 4
    - lines_out:
      - L79
      sources_out:
      - S3
      min_fault_a: 451.78638136321683
      sGroup: 4
    - lines_out:
      - L1213
      sources_out:
      - S2
      min_fault_a: 451.56481434659423
      sGroup: 4
    - lines_out:
      - L910
      sources_out:
      - S2
      min_fault_a: 451.5231647962598
      sGroup: 4
    - lines_out:
      - L613
      sources_out: []
      min_fault_a: 450.88018807935924
      sGroup: 4
    - lines_out: []
      sources_out:
      - S2
      min_fault_a: 450.8742792964688
      sGroup: 4
    - lines_out:
      - L914
      sources_out: []
      min_fault_a: 448.8689015995251
      sGroup: 4
    - lines_out:
      - L56
      sources_out: []
      min_fault_a: 448.73859989982225
      sGroup: 4
    - lines_out:
      - L612
      sources_out: []
      min_fault_a: 448.32073655171314
      sGroup: 4
    - lines_out:
      - L49
      sources_out: []
      min_fault_a: 447.4910958338464
      sGroup: 4
    - lines_out:
      - L1213
      sources_out: []
      min_fault_a: 447.2813154886591
      sGroup: 4
    - lines_out: []
      sources_out: []
      min_fault_a: 446.697320702075
      sGroup: 4
    - lines_out:
      - L25
      sources_out:
      - S2
      min_fault_a: 446.2929192185098
      sGroup: 4
    - lines_out:
      - L910
      sources_out: []
      min_fault_a: 446.0234321420751
      sGroup: 4
    - lines_out:
      - L15
      sources_out:
      - S8
      min_fault_a: 445.9314206643282
      sGroup: 4
    - lines_out:
      - L79
      sources_out:
      - S2
      min_fault_a: 444.33530516056106
      sGroup: 4
    - lines_out:
      - L79
      sources_out: []
      min_fault_a: 439.13427464485227
      sGroup: 4
    - lines_out:
      - L25
      sources_out: []
      min_fault_a: 437.60011940766225
      sGroup: 4
    - lines_out:
      - L15
      sources_out:
      - S3
      min_fault_a: 429.3257796077174
      sGroup: 4
    - lines_out:
      - L15
      sources_out:
      - S2
      min_fault_a: 425.7717473566144
      sGroup: 4
    - lines_out:
      - L25
      sources_out:
      - S3
      min_fault_a: 424.65803728859606
      sGroup: 4
    - lines_out:
      - L15
      sources_out: []
      min_fault_a: 407.7835630497762
      sGroup: 4
  R25:
    relay: R25
    width_a: 60.0
    groups:
    - sGroup: 1
      lower_a: 586.3138231650148
      upper_a: 646.3138231650148
      StrVal: 379.3092911820344
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 2
      lower_a: 526.3138231650148
      upper_a: 586.3138231650148
      StrVal: 379.3092911820344
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 3
      lower_a: 466.3138231650148
      upper_a: 526.3138231650148
      StrVal: 379.3092911820344
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 4
      lower_a: 406.3138231650148
      upper_a: 466.3138231650148
      StrVal: 379.3092911820344
      TmMult: 0.025
      curve: standard inverse/IEC
    selection:
    - lines_out:
      - L45
      sources_out: []
      min_fault_a: 646.3138231650148
      sGroup: 1
    - lines_out:
      - L45
      sources_out:
      - S6
      min_fault_a: 634.9333536614221
      sGroup: 1
    - lines_out:
      - L45
      sources_out:
      - S8
      min_fault_a: 614.5071805733089
      sGroup: 1
    - lines_out:
      - L45
      sources_out:
      - S2
      min_fault_a: 592.5064237312191
      sGroup: 1
    - lines_out:
      - L15
      sources_out:
      - S6
      min_fault_a: 587.1053371372853
      sGroup: 1
    - lines_out:
      - L24
      sources_out:
      - S6
      min_fault_a: 559.84737893829
      sGroup: 2
    - lines_out:
      - L34
      sources_out:
      - S6
      min_fault_a: 548.4616899081292
      sGroup: 2
    - lines_out:
      - L45
      sources_out:
      - S3
      min_fault_a: 541.5553719964655
      sGroup: 2
    - lines_out:
      - L34
      sources_out:
      - S2
      min_fault_a: 534.5976239527605
      sGroup: 2
    - lines_out:
      - L15
      sources_out:
      - S2
      min_fault_a: 526.4378199911047
      sGroup: 2
    - lines_out:
      - L24
      sources_out:
      - S8
      min_fault_a: 524.7299927888954
      sGroup: 3
    - lines_out:
      - L34
      sources_out:
      - S8
      min_fault_a: 524.1461270289009
      sGroup: 3
    - lines_out:
      - L34
      sources_out: []
      min_fault_a: 524.0343044515789
      sGroup: 3
    - lines_out:
      - L15
      sources_out:
      - S8
      min_fault_a: 519.848561682867
      sGroup: 3
    - lines_out:
      - L24
      sources_out: []
      min_fault_a: 515.0009200470431
      sGroup: 3
    - lines_out:
      - L79
      sources_out:
      - S6
      min_fault_a: 513.7345794046172
      sGroup: 3
    - lines_out:
      - L56
      sources_out: []
      min_fault_a: 508.91734457693974
      sGroup: 3
    - lines_out:
      - L56
      sources_out:
      - S2
      min_fault_a: 507.7636799228224
      sGroup: 3
    - lines_out:
      - L24
      sources_out:
      - S2
      min_fault_a: 505.9051634181026
      sGroup: 3
    - lines_out:
      - L914
      sources_out:
      - S6
      min_fault_a: 504.28778900692487
      sGroup: 3
    - lines_out:
      - L15
      sources_out: []
      min_fault_a: 503.5519503729468
      sGroup: 3
    - lines_out:
      - L15
      sources_out:
      - S3
      min_fault_a: 503.341363028084
      sGroup: 3
    - lines_out:
      - L910
      sources_out:
      - S6
      min_fault_a: 502.7091608821367
      sGroup: 3
    - lines_out:
      - L1314
      sources_out:
      - S6
      min_fault_a: 500.19587538058505
      sGroup: 3
    - lines_out:
      - L56
      sources_out:
      - S8
      min_fault_a: 499.07425554989163
      sGroup: 3
    - lines_out:
      - L1011
      sources_out:
      - S6
      min_fault_a: 498.93500938832744
      sGroup: 3
    - lines_out:
      - L23
      sources_out:
      - S6
      min_fault_a: 493.26972111959753
      sGroup: 3
    - lines_out:
      - L1213
      sources_out:
      - S6
      min_fault_a: 492.8251747387149
      sGroup: 3
    - lines_out:
      - L49
      sources_out:
      - S6
      min_fault_a: 492.7993421477547
      sGroup: 3
    - lines_out: []
      sources_out:
      - S6
      min_fault_a: 492.13050050351995
      sGroup: 3
    - lines_out:
      - L613
      sources_out:
      - S6
      min_fault_a: 491.9014550789775
      sGroup: 3
    - lines_out:
      - L611
      sources_out:
      - S6
      min_fault_a: 490.8787653508928
      sGroup: 3
    - lines_out:
      - L612
      sources_out:
      - S6
      min_fault_a: 490.7304022324385
      sGroup: 3
    - lines_out:
      - L79
      sources_out: []
      min_fault_a: 487.4795729954177
      sGroup: 3
    - lines_out:
      - L47
      sources_out:
      - S6
      min_fault_a: 486.1666959421169
      sGroup: 3
    - lines_out:
      - L78
      sources_out:
      - S6
      min_fault_a: 485.51217966151
      sGroup: 3
    - lines_out:
      - L79
      sources_out:
      - S2
      min_fault_a: 483.5495134607656
      sGroup: 3
    - lines_out:
      - L910
      sources_out: []
      min_fault_a: 480.73694887140726
      sGroup: 3
    - lines_out:
      - L914
      sources_out: []
      min_fault_a: 480.37555649146555
      sGroup: 3
    - lines_out: []
      sources_out: []
      min_fault_a: 477.7247906996123
      sGroup: 3
    - lines_out:
      - L1213
      sources_out: []
      min_fault_a: 477.63654633502796
      sGroup: 3
    - lines_out:
      - L79
      sources_out:
      - S8
      min_fault_a: 476.9737415440859
      sGroup: 3
    - lines_out:
      - L1011
      sources_out: []
      min_fault_a: 476.9724889424617
      sGroup: 3
    - lines_out:
      - L910
      sources_out:
      - S2
      min_fault_a: 476.8373943911673
      sGroup: 3
    - lines_out:
      - L1314
      sources_out: []
      min_fault_a: 476.7958563029841
      sGroup: 3
    - lines_out:
      - L914
      sources_out:
      - S2
      min_fault_a: 476.5031635055535
      sGroup: 3
    - lines_out:
      - L612
      sources_out: []
      min_fault_a: 476.0744266007239
      sGroup: 3
    - lines_out:
      - L613
      sources_out: []
      min_fault_a: 475.7541288642594
      sGroup: 3
    - lines_out: []
      sources_out:
      - S2
      min_fault_a: 475.1055694349832
      sGroup: 3
    - lines_out:
      - L1213
      sources_out:
      - S2
      min_fault_a: 474.986353397444
      sGroup: 3
    - lines_out:
      - L23
      sources_out: []
      min_fault_a: 474.97171554030916
      sGroup: 3
    - lines_out:
      - L56
      sources_out:
      - S6
      min_fault_a: 474.46675938266816
      sGroup: 3
    - lines_out:
      - L1011
      sources_out:
      - S2
      min_fault_a: 474.24930985620426
      sGroup: 3
    - lines_out:
      - L1314
      sources_out:
      - S2
      min_fault_a: 474.0108650574011
      sGroup: 3
    - lines_out:
      - L612
      sources_out:
      - S2
      min_fault_a: 473.75935871356404
      sGroup: 3
    - lines_out:
      - L910
      sources_out:
      - S8
      min_fault_a: 473.73508383936
      sGroup: 3
    - lines_out:
      - L23
      sources_out:
      - S8
      min_fault_a: 473.6193223329572
      sGroup: 3
    - lines_out:
      - L613
      sources_out:
      - S2
      min_fault_a: 473.37934906643216
      sGroup: 3
    - lines_out: []
      sources_out:
      - S8
      min_fault_a: 473.03160254465064
      sGroup: 3
    - lines_out:
      - L78
      sources_out:
      - S8
      min_fault_a: 473.031600759411
      sGroup: 3
    - lines_out:
      - L78
      sources_out: []
      min_fault_a: 473.0316007594102
      sGroup: 3
    - lines_out:
      - L914
      sources_out:
      - S8
      min_fault_a: 473.01751856373187
      sGroup: 3
    - lines_out:
      - L1213
      sources_out:
      - S8
      min_fault_a: 472.76915656164124
      sGroup: 3
    - lines_out:
      - L49
      sources_out: []
      min_fault_a: 472.5432674844494
      sGroup: 3
    - lines_out:
      - L23
      sources_out:
      - S2
      min_fault_a: 472.467251124395
      sGroup: 3
    - lines_out:
      - L612
      sources_out:
      - S8
      min_fault_a: 471.20812083806857
      sGroup: 3
    - lines_out:
      - L611
      sources_out: []
      min_fault_a: 470.704905435345
      sGroup: 3
    - lines_out:
      - L613
      sources_out:
      - S8
      min_fault_a: 470.414438351449
      sGroup: 3
    - lines_out:
      - L1011
      sources_out:
      - S8
      min_fault_a: 470.2479988139644
      sGroup: 3
    - lines_out:
      - L49
      sources_out:
      - S2
      min_fault_a: 470.1285939377362
      sGroup: 3
    - lines_out:
      - L1314
      sources_out:
      - S8
      min_fault_a: 469.6488773087469
      sGroup: 3
    - lines_out:
      - L49
      sources_out:
      - S8
      min_fault_a: 469.4176869459095
      sGroup: 3
    - lines_out:
      - L24
      sources_out:
      - S3
      min_fault_a: 469.1281697787587
      sGroup: 3
    - lines_out:
      - L611
      sources_out:
      - S2
      min_fault_a: 467.96751943767856
      sGroup: 3
    - lines_out:
      - L78
      sources_out:
      - S2
      min_fault_a: 466.41958213706465
      sGroup: 3
    - lines_out:
      - L56
      sources_out:
      - S3
      min_fault_a: 465.22557349188725
      sGroup: 4
    - lines_out:
      - L611
      sources_out:
      - S8
      min_fault_a: 464.0688602434713
      sGroup: 4
    - lines_out:
      - L47
      sources_out:
      - S8
      min_fault_a: 460.215261692982
      sGroup: 4
    - lines_out:
      - L23
      sources_out:
      - S3
      min_fault_a: 459.279744707772
      sGroup: 4
    - lines_out:
      - L47
      sources_out: []
      min_fault_a: 457.4607286660053
      sGroup: 4
    - lines_out:
      - L47
      sources_out:
      - S2
      min_fault_a: 449.1210207148132
      sGroup: 4
    - lines_out:
      - L79
      sources_out:
      - S3
      min_fault_a: 442.3771533640616
      sGroup: 4
    - lines_out:
      - L910
      sources_out:
      - S3
      min_fault_a: 434.2134626335789
      sGroup: 4
    - lines_out:
      - L914
      sources_out:
      - S3
      min_fault_a: 434.1854045959601
      sGroup: 4
    - lines_out: []
      sources_out:
      - S3
      min_fault_a: 434.17767636874635
      sGroup: 4
    - lines_out:
      - L1213
      sources_out:
      - S3
      min_fault_a: 434.14385601236444
      sGroup: 4
    - lines_out:
      - L34
      sources_out:
      - S3
      min_fault_a: 432.8475570967066
      sGroup: 4
    - lines_out:
      - L1011
      sources_out:
      - S3
      min_fault_a: 432.84114285935465
      sGroup: 4
    - lines_out:
      - L1314
      sources_out:
      - S3
      min_fault_a: 432.5553935044173
      sGroup: 4
    - lines_out:
      - L613
      sources_out:
      - S3
      min_fault_a: 432.5079278927272
      sGroup: 4
    - lines_out:
      - L612
      sources_out:
      - S3
      min_fault_a: 432.46950522364176
      sGroup: 4
    - lines_out:
      - L49
      sources_out:
      - S3
      min_fault_a: 428.8710032576395
      sGroup: 4
    - lines_out:
      - L611
      sources_out:
      - S3
      min_fault_a: 427.56979066886566
      sGroup: 4
    - lines_out:
      - L78
      sources_out:
      - S3
      min_fault_a: 426.0333694012405
      sGroup: 4
    - lines_out:
      - L47
      sources_out:
      - S3
      min_fault_a: 420.9917944333169
      sGroup: 4
  R32:
    relay: R32
    width_a: 40.0
    groups:
    - sGroup: 1
      lower_a: 400.3752802071161
      upper_a: 440.3752802071161
      StrVal: 324.66787752148826
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 2
      lower_a: 320.3752802071161
      upper_a: 360.3752802071161
      StrVal: 320.3752802071161
      TmMult: 0.025
      curve: standard inverse/IEC
    selection:
    - lines_out:
      - L34
      sources_out:
      - S1
      min_fault_a: 440.3752802071161
      sGroup: 1
    - lines_out:
      - L34
      sources_out: []
      min_fault_a: 438.82677676470036
      sGroup: 1
    - lines_out:
      - L34
      sources_out:
      - S8
      min_fault_a: 438.32995977672306
      sGroup: 1
    - lines_out:
      - L34
      sources_out:
      - S6
      min_fault_a: 437.88237364593135
      sGroup: 1
    - lines_out:
      - L34
      sources_out:
      - S2
      min_fault_a: 437.86241702967413
      sGroup: 1
    - lines_out:
      - L24
      sources_out:
      - S2
      min_fault_a: 348.2927683247863
      sGroup: 2
    - lines_out:
      - L12
      sources_out:
      - S2
      min_fault_a: 337.3619152381725
      sGroup: 2
    - lines_out:
      - L79
      sources_out:
      - S2
      min_fault_a: 335.7853269357789
      sGroup: 2
    - lines_out:
      - L25
      sources_out:
      - S2
      min_fault_a: 332.06161031677254
      sGroup: 2
    - lines_out:
      - L910
      sources_out:
      - S2
      min_fault_a: 331.963878427888
      sGroup: 2
    - lines_out:
      - L914
      sources_out:
      - S2
      min_fault_a: 331.07293622297203
      sGroup: 2
    - lines_out:
      - L56
      sources_out:
      - S2
      min_fault_a: 330.6829075662439
      sGroup: 2
    - lines_out:
      - L24
      sources_out: []
      min_fault_a: 330.1484926571007
      sGroup: 2
    - lines_out:
      - L45
      sources_out:
      - S2
      min_fault_a: 330.02103427232686
      sGroup: 2
    - lines_out: []
      sources_out:
      - S2
      min_fault_a: 329.97388582958314
      sGroup: 2
    - lines_out:
      - L1213
      sources_out:
      - S2
      min_fault_a: 329.786584545236
      sGroup: 2
    - lines_out:
      - L612
      sources_out:
      - S2
      min_fault_a: 329.0780392383255
      sGroup: 2
    - lines_out:
      - L49
      sources_out:
      - S2
      min_fault_a: 328.3207992936418
      sGroup: 2
    - lines_out:
      - L613
      sources_out:
      - S2
      min_fault_a: 328.1148799945159
      sGroup: 2
    - lines_out:
      - L1011
      sources_out:
      - S2
      min_fault_a: 327.724354587737
      sGroup: 2
    - lines_out:
      - L1314
      sources_out:
      - S2
      min_fault_a: 327.24701315204857
      sGroup: 2
    - lines_out:
      - L79
      sources_out: []
      min_fault_a: 326.2541651724006
      sGroup: 2
    - lines_out:
      - L79
      sources_out:
      - S1
      min_fault_a: 325.97526742788574
      sGroup: 2
    - lines_out:
      - L24
      sources_out:
      - S1
      min_fault_a: 325.91123444045496
      sGroup: 2
    - lines_out:
      - L45
      sources_out:
      - S1
      min_fault_a: 325.84983918277004
      sGroup: 2
  R34:
    relay: R34
    width_a: 45.0
    groups:
    - sGroup: 1
      lower_a: 423.6419713498692
      upper_a: 468.6419713498692
      StrVal: 372.8119345650132
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 2
      lower_a: 378.6419713498692
      upper_a: 423.6419713498692
      StrVal: 372.8119345650132
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 3
      lower_a: 333.6419713498692
      upper_a: 378.6419713498692
      StrVal: 333.6419713498692
      TmMult: 0.025
      curve: standard inverse/IEC
    selection:
    - lines_out:
      - L24
      sources_out:
      - S6
      min_fault_a: 468.6419713498692
      sGroup: 1
    - lines_out:
      - L24
      sources_out:
      - S8
      min_fault_a: 444.5896585301633
      sGroup: 1
    - lines_out:
      - L23
      sources_out:
      - S1
      min_fault_a: 439.7747806012133
      sGroup: 1
    - lines_out:
      - L23
      sources_out: []
      min_fault_a: 438.2610040447869
      sGroup: 1
    - lines_out:
      - L23
      sources_out:
      - S2
      min_fault_a: 437.8331407916445
      sGroup: 1
    - lines_out:
      - L23
      sources_out:
      - S8
      min_fault_a: 437.272957101979
      sGroup: 1
    - lines_out:
      - L23
      sources_out:
      - S6
      min_fault_a: 436.3550747207993
      sGroup: 1
    - lines_out:
      - L25
      sources_out:
      - S6
      min_fault_a: 426.02919926285045
      sGroup: 1
    - lines_out:
      - L24
      sources_out:
      - S1
      min_fault_a: 425.7601573586676
      sGroup: 1
    - lines_out:
      - L56
      sources_out:
      - S6
      min_fault_a: 422.56768401836825
      sGroup: 2
    - lines_out:
      - L78
      sources_out:
      - S6
      min_fault_a: 420.13858595762696
      sGroup: 2
    - lines_out:
      - L15
      sources_out:
      - S6
      min_fault_a: 419.09461092573184
      sGroup: 2
    - lines_out:
      - L24
      sources_out: []
      min_fault_a: 416.6988631731913
      sGroup: 2
    - lines_out:
      - L45
      sources_out:
      - S6
      min_fault_a: 411.0496550309781
      sGroup: 2
    - lines_out:
      - L611
      sources_out:
      - S6
      min_fault_a: 406.44262762894954
      sGroup: 2
    - lines_out:
      - L25
      sources_out:
      - S8
      min_fault_a: 406.0687990962054
      sGroup: 2
    - lines_out:
      - L613
      sources_out:
      - S6
      min_fault_a: 404.92584481173253
      sGroup: 2
    - lines_out:
      - L612
      sources_out:
      - S6
      min_fault_a: 404.68694129706137
      sGroup: 2
    - lines_out: []
      sources_out:
      - S6
      min_fault_a: 404.1821560643884
      sGroup: 2
    - lines_out:
      - L1213
      sources_out:
      - S6
      min_fault_a: 404.06943806318094
      sGroup: 2
    - lines_out:
      - L1011
      sources_out:
      - S6
      min_fault_a: 402.82827448377344
      sGroup: 2
    - lines_out:
      - L1314
      sources_out:
      - S6
      min_fault_a: 402.5402606951162
      sGroup: 2
    - lines_out:
      - L47
      sources_out:
      - S6
      min_fault_a: 401.0230302539409
      sGroup: 2
    - lines_out:
      - L49
      sources_out:
      - S6
      min_fault_a: 400.1290937530584
      sGroup: 2
    - lines_out:
      - L914
      sources_out:
      - S6
      min_fault_a: 398.9625853166514
      sGroup: 2
    - lines_out:
      - L910
      sources_out:
      - S6
      min_fault_a: 398.8712002987634
      sGroup: 2
    - lines_out:
      - L45
      sources_out:
      - S8
      min_fault_a: 398.25534094389815
      sGroup: 2
    - lines_out:
      - L611
      sources_out:
      - S8
      min_fault_a: 397.76754666331766
      sGroup: 2
    - lines_out:
      - L15
      sources_out:
      - S8
      min_fault_a: 396.07331975943544
      sGroup: 2
    - lines_out:
      - L79
      sources_out:
      - S6
      min_fault_a: 395.70200052074705
      sGroup: 2
    - lines_out:
      - L25
      sources_out:
      - S1
      min_fault_a: 394.9369128280242
      sGroup: 2
    - lines_out:
      - L1314
      sources_out:
      - S8
      min_fault_a: 394.6053146745781
      sGroup: 2
    - lines_out:
      - L1011
      sources_out:
      - S8
      min_fault_a: 394.0621019429236
      sGroup: 2
    - lines_out:
      - L613
      sources_out:
      - S8
      min_fault_a: 393.37602073977325
      sGroup: 2
    - lines_out:
      - L612
      sources_out:
      - S8
      min_fault_a: 392.37074430363214
      sGroup: 2
    - lines_out:
      - L1213
      sources_out:
      - S8
      min_fault_a: 391.7010440004173
      sGroup: 2
    - lines_out:
      - L56
      sources_out:
      - S8
      min_fault_a: 391.67112693952265
      sGroup: 2
    - lines_out: []
      sources_out:
      - S8
      min_fault_a: 391.4877201339307
      sGroup: 2
    - lines_out:
      - L78
      sources_out:
      - S8
      min_fault_a: 391.48771383279734
      sGroup: 2
    - lines_out:
      - L78
      sources_out: []
      min_fault_a: 391.4877138327951
      sGroup: 2
    - lines_out:
      - L914
      sources_out:
      - S8
      min_fault_a: 390.94500258856215
      sGroup: 2
    - lines_out:
      - L25
      sources_out: []
      min_fault_a: 390.35787744663264
      sGroup: 2
    - lines_out:
      - L910
      sources_out:
      - S8
      min_fault_a: 390.0140660131856
      sGroup: 2
    - lines_out:
      - L12
      sources_out:
      - S8
      min_fault_a: 389.38567005794704
      sGroup: 2
    - lines_out:
      - L49
      sources_out:
      - S8
      min_fault_a: 389.3131979958639
      sGroup: 2
    - lines_out:
      - L12
      sources_out:
      - S6
      min_fault_a: 388.88443053891615
      sGroup: 2
    - lines_out:
      - L47
      sources_out:
      - S8
      min_fault_a: 388.33175714499623
      sGroup: 2
    - lines_out:
      - L79
      sources_out:
      - S8
      min_fault_a: 388.28205433041285
      sGroup: 2
    - lines_out:
      - L611
      sources_out:
      - S1
      min_fault_a: 386.102931518322
      sGroup: 2
    - lines_out:
      - L45
      sources_out:
      - S1
      min_fault_a: 385.70282858857297
      sGroup: 2
    - lines_out:
      - L15
      sources_out:
      - S1
      min_fault_a: 385.59666074537387
      sGroup: 2
    - lines_out:
      - L12
      sources_out:
      - S1
      min_fault_a: 385.5929340856559
      sGroup: 2
    - lines_out:
      - L12
      sources_out: []
      min_fault_a: 382.93417544153647
      sGroup: 2
    - lines_out:
      - L1314
      sources_out:
      - S1
      min_fault_a: 382.39610281212987
      sGroup: 2
    - lines_out:
      - L613
      sources_out:
      - S1
      min_fault_a: 382.0234274329646
      sGroup: 2
    - lines_out:
      - L1011
      sources_out:
      - S1
      min_fault_a: 382.0186372567296
      sGroup: 2
    - lines_out:
      - L611
      sources_out: []
      min_fault_a: 381.86594747143545
      sGroup: 2
    - lines_out:
      - L24
      sources_out:
      - S2
      min_fault_a: 381.53365935400666
      sGroup: 2
    - lines_out:
      - L612
      sources_out:
      - S1
      min_fault_a: 381.18235634417306
      sGroup: 2
    - lines_out:
      - L1213
      sources_out:
      - S1
      min_fault_a: 380.38817195781957
      sGroup: 2
    - lines_out:
      - L47
      sources_out:
      - S1
      min_fault_a: 380.2931180678262
      sGroup: 2
    - lines_out: []
      sources_out:
      - S1
      min_fault_a: 380.2400134385243
      sGroup: 2
    - lines_out:
      - L914
      sources_out:
      - S1
      min_fault_a: 379.3019820264341
      sGroup: 2
    - lines_out:
      - L49
      sources_out:
      - S1
      min_fault_a: 379.1051007437541
      sGroup: 2
    - lines_out:
      - L56
      sources_out:
      - S1
      min_fault_a: 378.8217674353523
      sGroup: 2
    - lines_out:
      - L910
      sources_out:
      - S1
      min_fault_a: 378.59428799628563
      sGroup: 3
    - lines_out:
      - L1314
      sources_out: []
      min_fault_a: 378.51755472462776
      sGroup: 3
    - lines_out:
      - L1011
      sources_out: []
      min_fault_a: 378.12685852885556
      sGroup: 3
    - lines_out:
      - L613
      sources_out: []
      min_fault_a: 377.96935490602283
      sGroup: 3
    - lines_out:
      - L45
      sources_out: []
      min_fault_a: 377.8697149419715
      sGroup: 3
    - lines_out:
      - L612
      sources_out: []
      min_fault_a: 377.1136688660574
      sGroup: 3
    - lines_out:
      - L47
      sources_out: []
      min_fault_a: 376.60347003198535
      sGroup: 3
    - lines_out:
      - L1213
      sources_out: []
      min_fault_a: 376.43854010141325
      sGroup: 3
    - lines_out:
      - L15
      sources_out: []
      min_fault_a: 376.3202044230554
      sGroup: 3
    - lines_out: []
      sources_out: []
      min_fault_a: 376.2850595471773
      sGroup: 3
    - lines_out:
      - L79
      sources_out:
      - S1
      min_fault_a: 375.8438622192685
      sGroup: 3
    - lines_out:
      - L914
      sources_out: []
      min_fault_a: 374.84212063520675
      sGroup: 3
    - lines_out:
      - L49
      sources_out: []
      min_fault_a: 374.561482576057
      sGroup: 3
    - lines_out:
      - L910
      sources_out: []
      min_fault_a: 374.0606412943268
      sGroup: 3
    - lines_out:
      - L56
      sources_out: []
      min_fault_a: 374.0360574046324
      sGroup: 3
    - lines_out:
      - L78
      sources_out:
      - S1
      min_fault_a: 373.80724488813934
      sGroup: 3
  R42:
    relay: R42
    width_a: 55.0
    groups:
    - sGroup: 1
      lower_a: 529.9269246752787
      upper_a: 584.9269246752787
      StrVal: 385.03396558088906
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 2
      lower_a: 419.92692467527866
      upper_a: 474.92692467527866
      StrVal: 385.03396558088906
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 3
      lower_a: 364.92692467527866
      upper_a: 419.92692467527866
      StrVal: 364.92692467527866
      TmMult: 0.025
      curve: standard inverse/IEC
    selection:
    - lines_out:
      - L23
      sources_out:
      - S2
      min_fault_a: 584.9269246752787
      sGroup: 1
    - lines_out:
      - L23
      sources_out: []
      min_fault_a: 562.5992883859979
      sGroup: 1
    - lines_out:
      - L23
      sources_out:
      - S8
      min_fault_a: 471.89177692180243
      sGroup: 2
    - lines_out:
      - L23
      sources_out:
      - S1
      min_fault_a: 449.3183899095618
      sGroup: 2
    - lines_out:
      - L25
      sources_out:
      - S2
      min_fault_a: 441.621667402725
      sGroup: 2
    - lines_out:
      - L25
      sources_out:
      - S3
      min_fault_a: 437.2090487340793
      sGroup: 2
    - lines_out:
      - L25
      sources_out: []
      min_fault_a: 410.26469699091723
      sGroup: 3
    - lines_out:
      - L23
      sources_out:
      - S6
      min_fault_a: 392.85902251682745
      sGroup: 3
    - lines_out:
      - L25
      sources_out:
      - S8
      min_fault_a: 388.36557884373804
      sGroup: 3
    - lines_out:
      - L34
      sources_out:
      - S3
      min_fault_a: 385.7058705033954
      sGroup: 3
  R43:
    relay: R43
    width_a: 75.0
    groups:
    - sGroup: 1
      lower_a: 718.7040358888822
      upper_a: 793.7040358888822
      StrVal: 372.8119345650132
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 2
      lower_a: 568.7040358888822
      upper_a: 643.7040358888822
      StrVal: 372.8119345650132
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 3
      lower_a: 493.70403588888223
      upper_a: 568.7040358888822
      StrVal: 372.8119345650132
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 4
      lower_a: 418.70403588888223
      upper_a: 493.70403588888223
      StrVal: 372.8119345650132
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 5
      lower_a: 343.70403588888223
      upper_a: 418.70403588888223
      StrVal: 343.70403588888223
      TmMult: 0.025
      curve: standard inverse/IEC
    selection:
    - lines_out:
      - L23
      sources_out:
      - S3
      min_fault_a: 793.7040358888822
      sGroup: 1
    - lines_out:
      - L23
      sources_out: []
      min_fault_a: 578.2307394034119
      sGroup: 2
    - lines_out:
      - L24
      sources_out:
      - S3
      min_fault_a: 566.689050474281
      sGroup: 3
    - lines_out:
      - L23
      sources_out:
      - S2
      min_fault_a: 559.0046969150188
      sGroup: 3
    - lines_out:
      - L23
      sources_out:
      - S1
      min_fault_a: 547.8797830500687
      sGroup: 3
    - lines_out:
      - L47
      sources_out:
      - S3
      min_fault_a: 544.7622731268389
      sGroup: 3
    - lines_out:
      - L23
      sources_out:
      - S8
      min_fault_a: 543.3770138032057
      sGroup: 3
    - lines_out:
      - L23
      sources_out:
      - S6
      min_fault_a: 533.4332331363935
      sGroup: 3
    - lines_out:
      - L25
      sources_out:
      - S3
      min_fault_a: 529.4204856188112
      sGroup: 3
    - lines_out:
      - L25
      sources_out:
      - S2
      min_fault_a: 525.6503126644524
      sGroup: 3
    - lines_out:
      - L56
      sources_out:
      - S2
      min_fault_a: 523.366508092011
      sGroup: 3
    - lines_out: []
      sources_out:
      - S2
      min_fault_a: 520.8513667752719
      sGroup: 3
    - lines_out:
      - L1213
      sources_out:
      - S2
      min_fault_a: 520.0806402245557
      sGroup: 3
    - lines_out:
      - L612
      sources_out:
      - S2
      min_fault_a: 519.8314751368897
      sGroup: 3
    - lines_out:
      - L613
      sources_out:
      - S2
      min_fault_a: 518.5902735442285
      sGroup: 3
    - lines_out:
      - L24
      sources_out:
      - S2
      min_fault_a: 515.7601574167927
      sGroup: 3
    - lines_out:
      - L611
      sources_out:
      - S2
      min_fault_a: 512.6856257544688
      sGroup: 3
    - lines_out:
      - L78
      sources_out:
      - S3
      min_fault_a: 512.1164440115658
      sGroup: 3
    - lines_out:
      - L1011
      sources_out:
      - S2
      min_fault_a: 511.4575655903267
      sGroup: 3
    - lines_out:
      - L1314
      sources_out:
      - S2
      min_fault_a: 509.4890688517017
      sGroup: 3
    - lines_out:
      - L910
      sources_out:
      - S2
      min_fault_a: 507.4507935844147
      sGroup: 3
    - lines_out:
      - L56
      sources_out:
      - S3
      min_fault_a: 507.4182274080982
      sGroup: 3
    - lines_out: []
      sources_out:
      - S3
      min_fault_a: 506.16338049153296
      sGroup: 3
    - lines_out:
      - L914
      sources_out:
      - S2
      min_fault_a: 506.10475208777603
      sGroup: 3
    - lines_out:
      - L1213
      sources_out:
      - S3
      min_fault_a: 504.80606752152016
      sGroup: 3
    - lines_out:
      - L612
      sources_out:
      - S3
      min_fault_a: 503.974198533284
      sGroup: 3
    - lines_out:
      - L613
      sources_out:
      - S3
      min_fault_a: 503.102435313393
      sGroup: 3
    - lines_out:
      - L49
      sources_out:
      - S2
      min_fault_a: 500.39441517398524
      sGroup: 3
    - lines_out:
      - L611
      sources_out:
      - S3
      min_fault_a: 497.9701388309425
      sGroup: 3
    - lines_out:
      - L79
      sources_out:
      - S3
      min_fault_a: 497.20341532197125
      sGroup: 3
    - lines_out:
      - L25
      sources_out: []
      min_fault_a: 494.61759691816803
      sGroup: 3
    - lines_out:
      - L49
      sources_out:
      - S3
      min_fault_a: 494.3860940914367
      sGroup: 3
    - lines_out:
      - L1011
      sources_out:
      - S3
      min_fault_a: 491.4388552811843
      sGroup: 4
    - lines_out:
      - L1314
      sources_out:
      - S3
      min_fault_a: 488.4414510148185
      sGroup: 4
    - lines_out:
      - L24
      sources_out: []
      min_fault_a: 483.3277533651314
      sGroup: 4
    - lines_out:
      - L910
      sources_out:
      - S3
      min_fault_a: 477.9491678409784
      sGroup: 4
    - lines_out:
      - L914
      sources_out:
      - S3
      min_fault_a: 477.1650972394969
      sGroup: 4
    - lines_out:
      - L47
      sources_out:
      - S2
      min_fault_a: 469.52054705234485
      sGroup: 4
    - lines_out:
      - L45
      sources_out:
      - S2
      min_fault_a: 469.1974856184212
      sGroup: 4
    - lines_out:
      - L78
      sources_out:
      - S2
      min_fault_a: 454.5182852360818
      sGroup: 4
    - lines_out:
      - L47
      sources_out: []
      min_fault_a: 447.8866512594876
      sGroup: 4
    - lines_out:
      - L15
      sources_out:
      - S2
      min_fault_a: 443.0999356984876
      sGroup: 4
    - lines_out:
      - L12
      sources_out:
      - S3
      min_fault_a: 439.4788218107431
      sGroup: 4
    - lines_out:
      - L12
      sources_out:
      - S2
      min_fault_a: 438.12512261617815
      sGroup: 4
    - lines_out:
      - L45
      sources_out:
      - S3
      min_fault_a: 437.5870162872578
      sGroup: 4
    - lines_out:
      - L15
      sources_out:
      - S3
      min_fault_a: 432.13544146005245
      sGroup: 4
    - lines_out:
      - L56
      sources_out:
      - S8
      min_fault_a: 426.64525096135367
      sGroup: 4
    - lines_out:
      - L79
      sources_out:
      - S2
      min_fault_a: 423.22920570442244
      sGroup: 4
    - lines_out:
      - L25
      sources_out:
      - S8
      min_fault_a: 421.1872473009179
      sGroup: 4
    - lines_out:
      - L47
      sources_out:
      - S8
      min_fault_a: 417.1906204037997
      sGroup: 5
    - lines_out: []
      sources_out:
      - S8
      min_fault_a: 414.92692866745483
      sGroup: 5
    - lines_out:
      - L78
      sources_out:
      - S8
      min_fault_a: 414.926918071721
      sGroup: 5
    - lines_out:
      - L78
      sources_out: []
      min_fault_a: 414.92691807171843
      sGroup: 5
    - lines_out:
      - L613
      sources_out:
      - S8
      min_fault_a: 414.64711547744514
      sGroup: 5
    - lines_out:
      - L1213
      sources_out:
      - S8
      min_fault_a: 414.0769942410027
      sGroup: 5
    - lines_out:
      - L56
      sources_out: []
      min_fault_a: 413.93838048857754
      sGroup: 5
    - lines_out:
      - L612
      sources_out:
      - S8
      min_fault_a: 413.82104392278364
      sGroup: 5
    - lines_out: []
      sources_out: []
      min_fault_a: 410.6339385754843
      sGroup: 5
    - lines_out:
      - L611
      sources_out:
      - S8
      min_fault_a: 409.4487537451469
      sGroup: 5
    - lines_out:
      - L1213
      sources_out: []
      min_fault_a: 409.14293230669654
      sGroup: 5
    - lines_out:
      - L612
      sources_out: []
      min_fault_a: 408.80042553709217
      sGroup: 5
    - lines_out:
      - L613
      sources_out: []
      min_fault_a: 407.8341095792153
      sGroup: 5
    - lines_out:
      - L49
      sources_out:
      - S8
      min_fault_a: 407.0512663005719
      sGroup: 5
    - lines_out:
      - L1011
      sources_out:
      - S8
      min_fault_a: 403.5543574030069
      sGroup: 5
    - lines_out:
      - L611
      sources_out: []
      min_fault_a: 402.5379402977598
      sGroup: 5
    - lines_out:
      - L79
      sources_out: []
      min_fault_a: 401.309149795292
      sGroup: 5
    - lines_out:
      - L1314
      sources_out:
      - S8
      min_fault_a: 400.67601549649265
      sGroup: 5
    - lines_out:
      - L49
      sources_out: []
      min_fault_a: 400.0270063899363
      sGroup: 5
    - lines_out:
      - L1011
      sources_out: []
      min_fault_a: 395.80690628094436
      sGroup: 5
    - lines_out:
      - L24
      sources_out:
      - S8
      min_fault_a: 394.32117639016286
      sGroup: 5
    - lines_out:
      - L1314
      sources_out: []
      min_fault_a: 392.85029221968415
      sGroup: 5
    - lines_out:
      - L910
      sources_out:
      - S8
      min_fault_a: 389.6428974053245
      sGroup: 5
    - lines_out:
      - L914
      sources_out:
      - S8
      min_fault_a: 389.2522530643817
      sGroup: 5
    - lines_out:
      - L47
      sources_out:
      - S6
      min_fault_a: 386.2369790254565
      sGroup: 5
    - lines_out:
      - L910
      sources_out: []
      min_fault_a: 381.6040144800847
      sGroup: 5
    - lines_out:
      - L914
      sources_out: []
      min_fault_a: 381.1793762687976
      sGroup: 5
  R45:
    relay: R45
    width_a: 55.0
    groups:
    - sGroup: 1
      lower_a: 507.02240867534294
      upper_a: 562.022408675343
      StrVal: 253.51120433767147
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 2
      lower_a: 452.02240867534294
      upper_a: 507.02240867534294
      StrVal: 226.01120433767147
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 3
      lower_a: 397.02240867534294
      upper_a: 452.02240867534294
      StrVal: 205.58405576365305
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 4
      lower_a: 342.02240867534294
      upper_a: 397.02240867534294
      StrVal: 205.58405576365305
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 5
      lower_a: 287.02240867534294
      upper_a: 342.02240867534294
      StrVal: 205.58405576365305
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 6
      lower_a: 232.02240867534294
      upper_a: 287.02240867534294
      StrVal: 205.58405576365305
      TmMult: 0.025
      curve: standard inverse/IEC
    selection:
    - lines_out:
      - L25
      sources_out: []
      min_fault_a: 562.022408675343
      sGroup: 1
    - lines_out:
      - L25
      sources_out:
      - S8
      min_fault_a: 508.37862975191524
      sGroup: 1
    - lines_out:
      - L25
      sources_out:
      - S2
      min_fault_a: 498.5020475227551
      sGroup: 2
    - lines_out:
      - L56
      sources_out:
      - S2
      min_fault_a: 493.99016173720133
      sGroup: 2
    - lines_out:
      - L25
      sources_out:
      - S6
      min_fault_a: 493.58379150078355
      sGroup: 2
    - lines_out:
      - L56
      sources_out: []
      min_fault_a: 479.583122057922
      sGroup: 2
    - lines_out:
      - L25
      sources_out:
      - S1
      min_fault_a: 468.620054508856
      sGroup: 2
    - lines_out:
      - L25
      sources_out:
      - S3
      min_fault_a: 451.4541186266762
      sGroup: 3
    - lines_out:
      - L56
      sources_out:
      - S8
      min_fault_a: 447.6039325157268
      sGroup: 3
    - lines_out:
      - L23
      sources_out: []
      min_fault_a: 432.5737122827418
      sGroup: 3
    - lines_out:
      - L23
      sources_out:
      - S2
      min_fault_a: 431.7258381013287
      sGroup: 3
    - lines_out:
      - L79
      sources_out: []
      min_fault_a: 418.9883738679806
      sGroup: 3
    - lines_out:
      - L15
      sources_out:
      - S2
      min_fault_a: 411.59416792833446
      sGroup: 3
    - lines_out:
      - L79
      sources_out:
      - S2
      min_fault_a: 408.1909400102658
      sGroup: 3
    - lines_out:
      - L15
      sources_out: []
      min_fault_a: 406.93628595118184
      sGroup: 3
    - lines_out:
      - L24
      sources_out: []
      min_fault_a: 406.28653828693825
      sGroup: 3
    - lines_out:
      - L910
      sources_out: []
      min_fault_a: 403.32977994325125
      sGroup: 3
    - lines_out:
      - L914
      sources_out: []
      min_fault_a: 403.2684236032637
      sGroup: 3
    - lines_out:
      - L1314
      sources_out: []
      min_fault_a: 399.17487780279873
      sGroup: 3
    - lines_out:
      - L1011
      sources_out: []
      min_fault_a: 398.92819215940204
      sGroup: 3
    - lines_out: []
      sources_out: []
      min_fault_a: 398.30108250249486
      sGroup: 3
    - lines_out:
      - L1213
      sources_out: []
      min_fault_a: 398.2838710300171
      sGroup: 3
    - lines_out:
      - L56
      sources_out:
      - S1
      min_fault_a: 395.5003495382762
      sGroup: 4
    - lines_out:
      - L613
      sources_out: []
      min_fault_a: 395.46787896393727
      sGroup: 4
    - lines_out:
      - L612
      sources_out: []
      min_fault_a: 395.1677999473845
      sGroup: 4
    - lines_out:
      - L23
      sources_out:
      - S1
      min_fault_a: 394.07991502636077
      sGroup: 4
    - lines_out:
      - L914
      sources_out:
      - S2
      min_fault_a: 393.8431236994514
      sGroup: 4
    - lines_out:
      - L910
      sources_out:
      - S2
      min_fault_a: 393.36550326104634
      sGroup: 4
    - lines_out:
      - L12
      sources_out: []
      min_fault_a: 393.28739189382554
      sGroup: 4
    - lines_out:
      - L15
      sources_out:
      - S1
      min_fault_a: 393.2623377053188
      sGroup: 4
    - lines_out:
      - L12
      sources_out:
      - S1
      min_fault_a: 393.2466425126754
      sGroup: 4
    - lines_out: []
      sources_out:
      - S2
      min_fault_a: 391.0751707914842
      sGroup: 4
    - lines_out:
      - L1213
      sources_out:
      - S2
      min_fault_a: 391.00004385567433
      sGroup: 4
    - lines_out:
      - L1314
      sources_out:
      - S2
      min_fault_a: 390.9788956409033
      sGroup: 4
    - lines_out:
      - L1011
      sources_out:
      - S2
      min_fault_a: 390.7526294617768
      sGroup: 4
    - lines_out:
      - L49
      sources_out: []
      min_fault_a: 390.2857180435488
      sGroup: 4
    - lines_out:
      - L24
      sources_out:
      - S1
      min_fault_a: 389.78390523508347
      sGroup: 4
    - lines_out:
      - L613
      sources_out:
      - S2
      min_fault_a: 388.6790796456356
      sGroup: 4
    - lines_out:
      - L24
      sources_out:
      - S2
      min_fault_a: 388.32108278884465
      sGroup: 4
    - lines_out:
      - L612
      sources_out:
      - S2
      min_fault_a: 387.7381060150329
      sGroup: 4
    - lines_out:
      - L611
      sources_out: []
      min_fault_a: 387.73089412204723
      sGroup: 4
    - lines_out:
      - L56
      sources_out:
      - S3
      min_fault_a: 385.84350000222474
      sGroup: 4
    - lines_out:
      - L79
      sources_out:
      - S6
      min_fault_a: 382.73764883495505
      sGroup: 4
    - lines_out:
      - L49
      sources_out:
      - S2
      min_fault_a: 382.295798839697
      sGroup: 4
    - lines_out:
      - L23
      sources_out:
      - S8
      min_fault_a: 381.8193190219621
      sGroup: 4
    - lines_out:
      - L611
      sources_out:
      - S2
      min_fault_a: 378.1817219269416
      sGroup: 4
    - lines_out:
      - L79
      sources_out:
      - S1
      min_fault_a: 377.9889789337706
      sGroup: 4
    - lines_out:
      - L15
      sources_out:
      - S6
      min_fault_a: 373.5924559231548
      sGroup: 4
    - lines_out:
      - L15
      sources_out:
      - S8
      min_fault_a: 367.2345851103522
      sGroup: 4
    - lines_out:
      - L910
      sources_out:
      - S1
      min_fault_a: 361.65341942561037
      sGroup: 4
    - lines_out:
      - L914
      sources_out:
      - S1
      min_fault_a: 360.4443128752773
      sGroup: 4
    - lines_out:
      - L914
      sources_out:
      - S6
      min_fault_a: 360.3887810806107
      sGroup: 4
    - lines_out:
      - L47
      sources_out: []
      min_fault_a: 359.97232067294664
      sGroup: 4
    - lines_out:
      - L23
      sources_out:
      - S6
      min_fault_a: 357.7168125409751
      sGroup: 4
    - lines_out: []
      sources_out:
      - S1
      min_fault_a: 356.7252193712006
      sGroup: 4
    - lines_out:
      - L1213
      sources_out:
      - S1
      min_fault_a: 356.56392112167265
      sGroup: 4
    - lines_out:
      - L79
      sources_out:
      - S8
      min_fault_a: 356.2375482898685
      sGroup: 4
    - lines_out:
      - L910
      sources_out:
      - S6
      min_fault_a: 356.0767361521934
      sGroup: 4
    - lines_out:
      - L1314
      sources_out:
      - S6
      min_fault_a: 354.4818631476327
      sGroup: 4
    - lines_out:
      - L612
      sources_out:
      - S1
      min_fault_a: 353.68013660026367
      sGroup: 4
    - lines_out:
      - L1011
      sources_out:
      - S1
      min_fault_a: 353.1342878703313
      sGroup: 4
    - lines_out:
      - L613
      sources_out:
      - S1
      min_fault_a: 352.61029829200265
      sGroup: 4
    - lines_out:
      - L1314
      sources_out:
      - S1
      min_fault_a: 352.2890121729996
      sGroup: 4
    - lines_out:
      - L1011
      sources_out:
      - S6
      min_fault_a: 350.6859093657877
      sGroup: 4
    - lines_out:
      - L910
      sources_out:
      - S8
      min_fault_a: 349.4970184740175
      sGroup: 4
    - lines_out:
      - L78
      sources_out:
      - S8
      min_fault_a: 349.26173727754053
      sGroup: 4
    - lines_out:
      - L78
      sources_out: []
      min_fault_a: 349.2617372775397
      sGroup: 4
    - lines_out: []
      sources_out:
      - S8
      min_fault_a: 349.2617274878158
      sGroup: 4
    - lines_out:
      - L914
      sources_out:
      - S8
      min_fault_a: 349.00177882553794
      sGroup: 4
    - lines_out:
      - L1213
      sources_out:
      - S8
      min_fault_a: 348.8974055674897
      sGroup: 4
    - lines_out:
      - L15
      sources_out:
      - S3
      min_fault_a: 346.9228368371648
      sGroup: 4
    - lines_out:
      - L1011
      sources_out:
      - S8
      min_fault_a: 346.31753690024254
      sGroup: 4
    - lines_out:
      - L612
      sources_out:
      - S8
      min_fault_a: 345.80812003565825
      sGroup: 4
    - lines_out:
      - L49
      sources_out:
      - S1
      min_fault_a: 345.5616735141062
      sGroup: 4
    - lines_out:
      - L613
      sources_out:
      - S8
      min_fault_a: 345.51698416363234
      sGroup: 4
    - lines_out:
      - L1314
      sources_out:
      - S8
      min_fault_a: 345.4199164083201
      sGroup: 4
    - lines_out:
      - L49
      sources_out:
      - S8
      min_fault_a: 344.8552086655283
      sGroup: 4
    - lines_out:
      - L34
      sources_out: []
      min_fault_a: 342.4252656327746
      sGroup: 4
    - lines_out:
      - L47
      sources_out:
      - S2
      min_fault_a: 339.72664583359153
      sGroup: 5
    - lines_out:
      - L611
      sources_out:
      - S1
      min_fault_a: 339.2621618943978
      sGroup: 5
    - lines_out:
      - L12
      sources_out:
      - S2
      min_fault_a: 338.16318255129505
      sGroup: 5
    - lines_out:
      - L49
      sources_out:
      - S6
      min_fault_a: 336.23453388797503
      sGroup: 5
    - lines_out:
      - L611
      sources_out:
      - S8
      min_fault_a: 335.0582753823934
      sGroup: 5
    - lines_out:
      - L611
      sources_out:
      - S6
      min_fault_a: 335.0155749749915
      sGroup: 5
    - lines_out:
      - L79
      sources_out:
      - S3
      min_fault_a: 334.2320050880169
      sGroup: 5
    - lines_out:
      - L1213
      sources_out:
      - S6
      min_fault_a: 333.78183898542017
      sGroup: 5
    - lines_out:
      - L78
      sources_out:
      - S2
      min_fault_a: 333.50917126964947
      sGroup: 5
    - lines_out:
      - L613
      sources_out:
      - S6
      min_fault_a: 333.3743288793733
      sGroup: 5
    - lines_out:
      - L47
      sources_out:
      - S8
      min_fault_a: 332.96148254279626
      sGroup: 5
    - lines_out: []
      sources_out:
      - S6
      min_fault_a: 331.88437808714764
      sGroup: 5
    - lines_out:
      - L47
      sources_out:
      - S6
      min_fault_a: 331.0049871843538
      sGroup: 5
    - lines_out:
      - L34
      sources_out:
      - S2
      min_fault_a: 330.87206213871093
      sGroup: 5
    - lines_out:
      - L24
      sources_out:
      - S8
      min_fault_a: 330.7263986614142
      sGroup: 5
    - lines_out:
      - L612
      sources_out:
      - S6
      min_fault_a: 330.1524364632421
      sGroup: 5
    - lines_out:
      - L12
      sources_out:
      - S8
      min_fault_a: 327.9271978381478
      sGroup: 5
    - lines_out:
      - L56
      sources_out:
      - S6
      min_fault_a: 324.1356431783361
      sGroup: 5
    - lines_out:
      - L910
      sources_out:
      - S3
      min_fault_a: 317.54515110581644
      sGroup: 5
    - lines_out: []
      sources_out:
      - S3
      min_fault_a: 317.15716153547044
      sGroup: 5
    - lines_out:
      - L914
      sources_out:
      - S3
      min_fault_a: 317.11844983828917
      sGroup: 5
    - lines_out:
      - L1213
      sources_out:
      - S3
      min_fault_a: 316.99142678704186
      sGroup: 5
    - lines_out:
      - L612
      sources_out:
      - S3
      min_fault_a: 314.0179482713254
      sGroup: 5
    - lines_out:
      - L1011
      sources_out:
      - S3
      min_fault_a: 313.99075995719477
      sGroup: 5
    - lines_out:
      - L613
      sources_out:
      - S3
      min_fault_a: 313.75321857913923
      sGroup: 5
    - lines_out:
      - L1314
      sources_out:
      - S3
      min_fault_a: 313.24008155449184
      sGroup: 5
    - lines_out:
      - L49
      sources_out:
      - S3
      min_fault_a: 307.97066713330327
      sGroup: 5
    - lines_out:
      - L34
      sources_out:
      - S3
      min_fault_a: 304.11485011385804
      sGroup: 5
    - lines_out:
      - L611
      sources_out:
      - S3
      min_fault_a: 303.4548315810179
      sGroup: 5
    - lines_out:
      - L24
      sources_out:
      - S6
      min_fault_a: 303.0600265385789
      sGroup: 5
    - lines_out:
      - L23
      sources_out:
      - S3
      min_fault_a: 301.1980577336459
      sGroup: 5
    - lines_out:
      - L47
      sources_out:
      - S1
      min_fault_a: 300.2333376602266
      sGroup: 5
    - lines_out:
      - L34
      sources_out:
      - S1
      min_fault_a: 298.80143978285855
      sGroup: 5
    - lines_out:
      - L24
      sources_out:
      - S3
      min_fault_a: 296.9071062527225
      sGroup: 5
    - lines_out:
      - L78
      sources_out:
      - S1
      min_fault_a: 296.86213145953536
      sGroup: 5
    - lines_out:
      - L12
      sources_out:
      - S6
      min_fault_a: 295.33035123391903
      sGroup: 5
    - lines_out:
      - L47
      sources_out:
      - S3
      min_fault_a: 294.37931932959236
      sGroup: 5
    - lines_out:
      - L34
      sources_out:
      - S8
      min_fault_a: 289.5335520594016
      sGroup: 5
    - lines_out:
      - L78
      sources_out:
      - S6
      min_fault_a: 287.806147189358
      sGroup: 5
    - lines_out:
      - L78
      sources_out:
      - S3
      min_fault_a: 271.6558902468944
      sGroup: 6
    - lines_out:
      - L34
      sources_out:
      - S6
      min_fault_a: 266.87639218593705
      sGroup: 6
    - lines_out:
      - L12
      sources_out:
      - S3
      min_fault_a: 265.187981658015
      sGroup: 6
  R47:
    relay: R47
    width_a: 100.0
    groups:
    - sGroup: 1
      lower_a: 904.3512450088004
      upper_a: 1004.3512450088004
      StrVal: 452.1756225044002
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 2
      lower_a: 804.3512450088004
      upper_a: 904.3512450088004
      StrVal: 402.1756225044002
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 3
      lower_a: 704.3512450088004
      upper_a: 804.3512450088004
      StrVal: 352.1756225044002
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 4
      lower_a: 604.3512450088004
      upper_a: 704.3512450088004
      StrVal: 303.4010438286651
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 5
      lower_a: 504.35124500880045
      upper_a: 604.3512450088004
      StrVal: 303.4010438286651
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 6
      lower_a: 404.35124500880045
      upper_a: 504.35124500880045
      StrVal: 303.4010438286651
      TmMult: 0.025
      curve: standard inverse/IEC
    selection:
    - lines_out:
      - L79
      sources_out:
      - S8
      min_fault_a: 1004.3512450088004
      sGroup: 1
    - lines_out:
      - L79
      sources_out:
      - S3
      min_fault_a: 984.4364010115877
      sGroup: 1
    - lines_out:
      - L79
      sources_out: []
      min_fault_a: 906.3327514454488
      sGroup: 1
    - lines_out:
      - L79
      sources_out:
      - S2
      min_fault_a: 893.1138081176236
      sGroup: 2
    - lines_out:
      - L49
      sources_out:
      - S6
      min_fault_a: 829.6547880994469
      sGroup: 2
    - lines_out:
      - L79
      sources_out:
      - S6
      min_fault_a: 822.1302229268667
      sGroup: 2
    - lines_out:
      - L56
      sources_out:
      - S6
      min_fault_a: 820.3761889688411
      sGroup: 2
    - lines_out:
      - L49
      sources_out:
      - S8
      min_fault_a: 808.1773992199402
      sGroup: 2
    - lines_out:
      - L78
      sources_out:
      - S6
      min_fault_a: 801.2512695354112
      sGroup: 3
    - lines_out:
      - L34
      sources_out:
      - S6
      min_fault_a: 801.2296234898648
      sGroup: 3
    - lines_out:
      - L34
      sources_out:
      - S8
      min_fault_a: 785.8505318125794
      sGroup: 3
    - lines_out:
      - L611
      sources_out:
      - S8
      min_fault_a: 785.0155236384543
      sGroup: 3
    - lines_out:
      - L56
      sources_out:
      - S8
      min_fault_a: 779.4415919037427
      sGroup: 3
    - lines_out:
      - L1314
      sources_out:
      - S8
      min_fault_a: 769.0746821438343
      sGroup: 3
    - lines_out:
      - L23
      sources_out:
      - S8
      min_fault_a: 768.1523041328079
      sGroup: 3
    - lines_out:
      - L1011
      sources_out:
      - S8
      min_fault_a: 764.9767322243712
      sGroup: 3
    - lines_out:
      - L25
      sources_out:
      - S8
      min_fault_a: 758.7437324633215
      sGroup: 3
    - lines_out:
      - L25
      sources_out:
      - S6
      min_fault_a: 756.7005478597798
      sGroup: 3
    - lines_out:
      - L23
      sources_out:
      - S6
      min_fault_a: 756.027780585344
      sGroup: 3
    - lines_out:
      - L613
      sources_out:
      - S8
      min_fault_a: 755.2151900977161
      sGroup: 3
    - lines_out:
      - L611
      sources_out:
      - S6
      min_fault_a: 747.8660817281784
      sGroup: 3
    - lines_out:
      - L914
      sources_out:
      - S8
      min_fault_a: 747.8305204651624
      sGroup: 3
    - lines_out:
      - L78
      sources_out:
      - S2
      min_fault_a: 747.2823542939656
      sGroup: 3
    - lines_out:
      - L612
      sources_out:
      - S8
      min_fault_a: 746.9119778593106
      sGroup: 3
    - lines_out:
      - L23
      sources_out:
      - S2
      min_fault_a: 744.1725293688776
      sGroup: 3
    - lines_out:
      - L1213
      sources_out:
      - S8
      min_fault_a: 743.7997513129152
      sGroup: 3
    - lines_out:
      - L49
      sources_out:
      - S2
      min_fault_a: 742.5418269569665
      sGroup: 3
    - lines_out: []
      sources_out:
      - S8
      min_fault_a: 741.9671836012641
      sGroup: 3
    - lines_out:
      - L78
      sources_out:
      - S8
      min_fault_a: 741.9671588138724
      sGroup: 3
    - lines_out:
      - L78
      sources_out: []
      min_fault_a: 741.9671588138668
      sGroup: 3
    - lines_out:
      - L910
      sources_out:
      - S8
      min_fault_a: 740.5984055553012
      sGroup: 3
    - lines_out:
      - L613
      sources_out:
      - S6
      min_fault_a: 740.5248340820002
      sGroup: 3
    - lines_out:
      - L79
      sources_out:
      - S1
      min_fault_a: 740.0971144733702
      sGroup: 3
    - lines_out:
      - L49
      sources_out: []
      min_fault_a: 739.3642273764019
      sGroup: 3
    - lines_out:
      - L612
      sources_out:
      - S6
      min_fault_a: 738.2938248768526
      sGroup: 3
    - lines_out: []
      sources_out:
      - S6
      min_fault_a: 736.6211632893139
      sGroup: 3
    - lines_out:
      - L1213
      sources_out:
      - S6
      min_fault_a: 736.503802568756
      sGroup: 3
    - lines_out:
      - L1011
      sources_out:
      - S6
      min_fault_a: 734.2112111140771
      sGroup: 3
    - lines_out:
      - L1314
      sources_out:
      - S6
      min_fault_a: 733.6987060372317
      sGroup: 3
    - lines_out:
      - L34
      sources_out: []
      min_fault_a: 724.2814999372837
      sGroup: 3
    - lines_out:
      - L611
      sources_out:
      - S2
      min_fault_a: 722.6341893921166
      sGroup: 3
    - lines_out:
      - L611
      sources_out: []
      min_fault_a: 720.231479776528
      sGroup: 3
    - lines_out:
      - L56
      sources_out:
      - S2
      min_fault_a: 720.2016179679515
      sGroup: 3
    - lines_out:
      - L914
      sources_out:
      - S6
      min_fault_a: 716.9498524702351
      sGroup: 3
    - lines_out:
      - L910
      sources_out:
      - S6
      min_fault_a: 715.0778326772904
      sGroup: 3
    - lines_out:
      - L78
      sources_out:
      - S3
      min_fault_a: 714.1643449267145
      sGroup: 3
    - lines_out:
      - L23
      sources_out: []
      min_fault_a: 708.5733312872986
      sGroup: 3
    - lines_out:
      - L56
      sources_out: []
      min_fault_a: 707.2093941203101
      sGroup: 3
    - lines_out:
      - L1314
      sources_out:
      - S2
      min_fault_a: 706.7426422553074
      sGroup: 3
    - lines_out:
      - L56
      sources_out:
      - S3
      min_fault_a: 705.0917421384354
      sGroup: 3
    - lines_out:
      - L1314
      sources_out: []
      min_fault_a: 704.0377337730108
      sGroup: 4
    - lines_out:
      - L1011
      sources_out:
      - S2
      min_fault_a: 703.0012565106632
      sGroup: 4
    - lines_out:
      - L1011
      sources_out: []
      min_fault_a: 700.3153738862846
      sGroup: 4
    - lines_out:
      - L25
      sources_out: []
      min_fault_a: 698.1237218740015
      sGroup: 4
    - lines_out:
      - L613
      sources_out:
      - S2
      min_fault_a: 697.3570362294508
      sGroup: 4
    - lines_out:
      - L49
      sources_out:
      - S3
      min_fault_a: 695.7729856136375
      sGroup: 4
    - lines_out:
      - L611
      sources_out:
      - S3
      min_fault_a: 695.3202639731479
      sGroup: 4
    - lines_out:
      - L613
      sources_out: []
      min_fault_a: 693.4275516356134
      sGroup: 4
    - lines_out:
      - L34
      sources_out:
      - S2
      min_fault_a: 693.1903004066843
      sGroup: 4
    - lines_out:
      - L12
      sources_out:
      - S8
      min_fault_a: 690.2467509155811
      sGroup: 4
    - lines_out:
      - L612
      sources_out:
      - S2
      min_fault_a: 689.706631995124
      sGroup: 4
    - lines_out:
      - L15
      sources_out:
      - S8
      min_fault_a: 688.5257822015786
      sGroup: 4
    - lines_out:
      - L914
      sources_out:
      - S2
      min_fault_a: 687.0887283371526
      sGroup: 4
    - lines_out:
      - L1213
      sources_out:
      - S2
      min_fault_a: 686.8872403152168
      sGroup: 4
    - lines_out:
      - L25
      sources_out:
      - S2
      min_fault_a: 686.5411140145725
      sGroup: 4
    - lines_out:
      - L1314
      sources_out:
      - S3
      min_fault_a: 686.4968052866739
      sGroup: 4
    - lines_out:
      - L612
      sources_out: []
      min_fault_a: 686.0650601045337
      sGroup: 4
    - lines_out: []
      sources_out:
      - S2
      min_fault_a: 685.1233700628692
      sGroup: 4
    - lines_out:
      - L914
      sources_out: []
      min_fault_a: 684.1737886626455
      sGroup: 4
    - lines_out:
      - L1213
      sources_out: []
      min_fault_a: 682.9737481699366
      sGroup: 4
    - lines_out: []
      sources_out: []
      min_fault_a: 681.3179170984478
      sGroup: 4
    - lines_out:
      - L1011
      sources_out:
      - S3
      min_fault_a: 679.9642269742911
      sGroup: 4
    - lines_out:
      - L910
      sources_out:
      - S2
      min_fault_a: 679.94883428508
      sGroup: 4
    - lines_out:
      - L910
      sources_out: []
      min_fault_a: 676.9293260600151
      sGroup: 4
    - lines_out:
      - L914
      sources_out:
      - S3
      min_fault_a: 671.018505540909
      sGroup: 4
    - lines_out:
      - L613
      sources_out:
      - S3
      min_fault_a: 664.7675472649945
      sGroup: 4
    - lines_out:
      - L910
      sources_out:
      - S3
      min_fault_a: 661.4480844327202
      sGroup: 4
    - lines_out:
      - L612
      sources_out:
      - S3
      min_fault_a: 655.5860110817212
      sGroup: 4
    - lines_out:
      - L49
      sources_out:
      - S1
      min_fault_a: 655.0346132329256
      sGroup: 4
    - lines_out:
      - L1213
      sources_out:
      - S3
      min_fault_a: 653.3277722390044
      sGroup: 4
    - lines_out: []
      sources_out:
      - S3
      min_fault_a: 650.5596479391903
      sGroup: 4
    - lines_out:
      - L24
      sources_out:
      - S8
      min_fault_a: 646.5861294823843
      sGroup: 4
    - lines_out:
      - L12
      sources_out:
      - S6
      min_fault_a: 644.7545891739124
      sGroup: 4
    - lines_out:
      - L24
      sources_out:
      - S6
      min_fault_a: 637.7258444032238
      sGroup: 4
    - lines_out:
      - L12
      sources_out: []
      min_fault_a: 637.3772857867277
      sGroup: 4
    - lines_out:
      - L611
      sources_out:
      - S1
      min_fault_a: 637.2531226870449
      sGroup: 4
    - lines_out:
      - L25
      sources_out:
      - S3
      min_fault_a: 634.2901703123541
      sGroup: 4
    - lines_out:
      - L45
      sources_out:
      - S8
      min_fault_a: 632.5677909340081
      sGroup: 4
    - lines_out:
      - L15
      sources_out: []
      min_fault_a: 628.1689461639673
      sGroup: 4
    - lines_out:
      - L15
      sources_out:
      - S6
      min_fault_a: 626.9656270099258
      sGroup: 4
    - lines_out:
      - L25
      sources_out:
      - S1
      min_fault_a: 624.4207623331606
      sGroup: 4
    - lines_out:
      - L613
      sources_out:
      - S1
      min_fault_a: 622.2306630777055
      sGroup: 4
    - lines_out:
      - L12
      sources_out:
      - S1
      min_fault_a: 616.3386595568414
      sGroup: 4
    - lines_out:
      - L15
      sources_out:
      - S1
      min_fault_a: 616.3362837460219
      sGroup: 4
    - lines_out:
      - L612
      sources_out:
      - S1
      min_fault_a: 616.1982330184428
      sGroup: 4
    - lines_out:
      - L1213
      sources_out:
      - S1
      min_fault_a: 611.942927792359
      sGroup: 4
    - lines_out:
      - L1011
      sources_out:
      - S1
      min_fault_a: 611.4678598657322
      sGroup: 4
    - lines_out:
      - L1314
      sources_out:
      - S1
      min_fault_a: 611.4528777396579
      sGroup: 4
    - lines_out: []
      sources_out:
      - S1
      min_fault_a: 611.312322539435
      sGroup: 4
    - lines_out:
      - L23
      sources_out:
      - S1
      min_fault_a: 608.7331888093253
      sGroup: 4
    - lines_out:
      - L23
      sources_out:
      - S3
      min_fault_a: 607.7949778252982
      sGroup: 4
    - lines_out:
      - L78
      sources_out:
      - S1
      min_fault_a: 607.2733656882713
      sGroup: 4
    - lines_out:
      - L24
      sources_out:
      - S3
      min_fault_a: 604.0871162132335
      sGroup: 5
    - lines_out:
      - L45
      sources_out:
      - S6
      min_fault_a: 603.5400001346371
      sGroup: 5
    - lines_out:
      - L34
      sources_out:
      - S3
      min_fault_a: 596.9651842477257
      sGroup: 5
    - lines_out:
      - L15
      sources_out:
      - S2
      min_fault_a: 592.531058677669
      sGroup: 5
    - lines_out:
      - L24
      sources_out: []
      min_fault_a: 590.062639604502
      sGroup: 5
    - lines_out:
      - L914
      sources_out:
      - S1
      min_fault_a: 585.8759737989664
      sGroup: 5
    - lines_out:
      - L56
      sources_out:
      - S1
      min_fault_a: 585.6101460442388
      sGroup: 5
    - lines_out:
      - L910
      sources_out:
      - S1
      min_fault_a: 581.4806749892243
      sGroup: 5
    - lines_out:
      - L12
      sources_out:
      - S2
      min_fault_a: 578.7068788875782
      sGroup: 5
    - lines_out:
      - L45
      sources_out: []
      min_fault_a: 576.0125127163974
      sGroup: 5
    - lines_out:
      - L24
      sources_out:
      - S2
      min_fault_a: 569.0379033293344
      sGroup: 5
    - lines_out:
      - L45
      sources_out:
      - S1
      min_fault_a: 565.9303260910842
      sGroup: 5
    - lines_out:
      - L24
      sources_out:
      - S1
      min_fault_a: 559.532920925665
      sGroup: 5
    - lines_out:
      - L45
      sources_out:
      - S2
      min_fault_a: 550.5588094438933
      sGroup: 5
    - lines_out:
      - L15
      sources_out:
      - S3
      min_fault_a: 534.8314516840425
      sGroup: 5
    - lines_out:
      - L45
      sources_out:
      - S3
      min_fault_a: 512.1139341184755
      sGroup: 5
    - lines_out:
      - L12
      sources_out:
      - S3
      min_fault_a: 495.0482766548223
      sGroup: 6
    - lines_out:
      - L34
      sources_out:
      - S1
      min_fault_a: 490.86103965488684
      sGroup: 6
  R49:
    relay: R49
    width_a: 75.0
    groups:
    - sGroup: 1
      lower_a: 705.2054999612416
      upper_a: 780.2054999612416
      StrVal: 472.1639835618463
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 2
      lower_a: 630.2054999612416
      upper_a: 705.2054999612416
      StrVal: 472.1639835618463
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 3
      lower_a: 555.2054999612416
      upper_a: 630.2054999612416
      StrVal: 472.1639835618463
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 4
      lower_a: 480.20549996124157
      upper_a: 555.2054999612416
      StrVal: 472.1639835618463
      TmMult: 0.025
      curve: standard inverse/IEC
    selection:
    - lines_out:
      - L79
      sources_out:
      - S6
      min_fault_a: 780.2054999612416
      sGroup: 1
    - lines_out:
      - L79
      sources_out: []
      min_fault_a: 688.555533961486
      sGroup: 2
    - lines_out:
      - L79
      sources_out:
      - S2
      min_fault_a: 631.782831832977
      sGroup: 2
    - lines_out:
      - L47
      sources_out:
      - S6
      min_fault_a: 629.0020874776571
      sGroup: 3
    - lines_out:
      - L79
      sources_out:
      - S8
      min_fault_a: 616.1170537639928
      sGroup: 3
    - lines_out:
      - L79
      sources_out:
      - S1
      min_fault_a: 611.3420398782076
      sGroup: 3
    - lines_out:
      - L47
      sources_out:
      - S8
      min_fault_a: 598.0844891675652
      sGroup: 3
    - lines_out:
      - L79
      sources_out:
      - S3
      min_fault_a: 592.8574816136633
      sGroup: 3
    - lines_out:
      - L47
      sources_out: []
      min_fault_a: 546.5202943417607
      sGroup: 4
    - lines_out:
      - L47
      sources_out:
      - S2
      min_fault_a: 503.5405820302646
      sGroup: 4
  R51:
    relay: R51
    width_a: 65.0
    groups:
    - sGroup: 1
      lower_a: 625.8357365483971
      upper_a: 690.8357365483971
      StrVal: 485.7758230803534
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 2
      lower_a: 560.8357365483971
      upper_a: 625.8357365483971
      StrVal: 485.7758230803534
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 3
      lower_a: 495.8357365483971
      upper_a: 560.8357365483971
      StrVal: 485.7758230803534
      TmMult: 0.025
      curve: standard inverse/IEC
    selection:
    - lines_out:
      - L12
      sources_out: []
      min_fault_a: 690.8357365483971
      sGroup: 1
    - lines_out:
      - L12
      sources_out:
      - S1
      min_fault_a: 678.1615568615418
      sGroup: 1
    - lines_out:
      - L12
      sources_out:
      - S8
      min_fault_a: 585.3791123862609
      sGroup: 2
    - lines_out:
      - L12
      sources_out:
      - S2
      min_fault_a: 509.9392164324474
      sGroup: 3
  R52:
    relay: R52
    width_a: 55.0
    groups:
    - sGroup: 1
      lower_a: 527.9303011756343
      upper_a: 582.9303011756343
      StrVal: 379.3092911820344
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 2
      lower_a: 472.9303011756343
      upper_a: 527.9303011756343
      StrVal: 379.3092911820344
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 3
      lower_a: 417.9303011756343
      upper_a: 472.9303011756343
      StrVal: 379.3092911820344
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 4
      lower_a: 362.9303011756343
      upper_a: 417.9303011756343
      StrVal: 362.9303011756343
      TmMult: 0.025
      curve: standard inverse/IEC
    selection:
    - lines_out:
      - L24
      sources_out:
      - S2
      min_fault_a: 582.9303011756343
      sGroup: 1
    - lines_out:
      - L23
      sources_out:
      - S2
      min_fault_a: 567.9685203852143
      sGroup: 1
    - lines_out:
      - L24
      sources_out:
      - S3
      min_fault_a: 554.065378602327
      sGroup: 1
    - lines_out:
      - L24
      sources_out: []
      min_fault_a: 539.9861434680616
      sGroup: 1
    - lines_out:
      - L23
      sources_out: []
      min_fault_a: 529.4439012026587
      sGroup: 1
    - lines_out:
      - L12
      sources_out:
      - S2
      min_fault_a: 523.7282508336474
      sGroup: 2
    - lines_out:
      - L45
      sources_out:
      - S2
      min_fault_a: 523.385846631197
      sGroup: 2
    - lines_out:
      - L45
      sources_out:
      - S3
      min_fault_a: 510.15033459886234
      sGroup: 2
    - lines_out:
      - L12
      sources_out:
      - S3
      min_fault_a: 502.7395307063953
      sGroup: 2
    - lines_out:
      - L47
      sources_out:
      - S2
      min_fault_a: 498.07998022450414
      sGroup: 2
    - lines_out:
      - L24
      sources_out:
      - S8
      min_fault_a: 497.60124565350617
      sGroup: 2
    - lines_out:
      - L611
      sources_out:
      - S2
      min_fault_a: 492.7796798569002
      sGroup: 2
    - lines_out:
      - L1314
      sources_out:
      - S2
      min_fault_a: 492.0115450100803
      sGroup: 2
    - lines_out:
      - L23
      sources_out:
      - S8
      min_fault_a: 490.6146809781198
      sGroup: 2
    - lines_out:
      - L1011
      sources_out:
      - S2
      min_fault_a: 489.5718380625209
      sGroup: 2
    - lines_out:
      - L34
      sources_out:
      - S3
      min_fault_a: 486.78757994129927
      sGroup: 2
    - lines_out:
      - L914
      sources_out:
      - S2
      min_fault_a: 483.2213823644978
      sGroup: 2
    - lines_out:
      - L613
      sources_out:
      - S2
      min_fault_a: 482.3118059624286
      sGroup: 2
    - lines_out:
      - L45
      sources_out: []
      min_fault_a: 480.75800325781853
      sGroup: 2
    - lines_out:
      - L49
      sources_out:
      - S2
      min_fault_a: 480.0296772183976
      sGroup: 2
    - lines_out:
      - L1213
      sources_out:
      - S2
      min_fault_a: 479.2756626464135
      sGroup: 2
    - lines_out:
      - L79
      sources_out:
      - S2
      min_fault_a: 479.10527134521135
      sGroup: 2
    - lines_out:
      - L910
      sources_out:
      - S2
      min_fault_a: 479.00519435296184
      sGroup: 2
    - lines_out:
      - L23
      sources_out:
      - S3
      min_fault_a: 478.62075888536384
      sGroup: 2
    - lines_out:
      - L612
      sources_out:
      - S2
      min_fault_a: 478.5524626892516
      sGroup: 2
    - lines_out: []
      sources_out:
      - S2
      min_fault_a: 478.1977292147973
      sGroup: 2
    - lines_out:
      - L45
      sources_out:
      - S8
      min_fault_a: 477.89335075597523
      sGroup: 2
    - lines_out:
      - L47
      sources_out:
      - S3
      min_fault_a: 476.6658441767899
      sGroup: 2
    - lines_out:
      - L34
      sources_out:
      - S2
      min_fault_a: 475.4537116793583
      sGroup: 2
    - lines_out:
      - L78
      sources_out:
      - S2
      min_fault_a: 468.8479981567171
      sGroup: 3
    - lines_out:
      - L611
      sources_out:
      - S3
      min_fault_a: 464.4835099736763
      sGroup: 3
    - lines_out:
      - L1314
      sources_out:
      - S3
      min_fault_a: 462.848896578434
      sGroup: 3
    - lines_out:
      - L47
      sources_out: []
      min_fault_a: 462.32104148356535
      sGroup: 3
    - lines_out:
      - L1011
      sources_out:
      - S3
      min_fault_a: 460.3726535729658
      sGroup: 3
    - lines_out:
      - L611
      sources_out: []
      min_fault_a: 456.9011650832052
      sGroup: 3
    - lines_out:
      - L1314
      sources_out: []
      min_fault_a: 456.00851041251303
      sGroup: 3
    - lines_out:
      - L12
      sources_out:
      - S8
      min_fault_a: 454.019046537821
      sGroup: 3
    - lines_out:
      - L1011
      sources_out: []
      min_fault_a: 453.65164592909605
      sGroup: 3
    - lines_out:
      - L613
      sources_out:
      - S3
      min_fault_a: 453.3412262251168
      sGroup: 3
    - lines_out:
      - L914
      sources_out:
      - S3
      min_fault_a: 453.0431256123045
      sGroup: 3
    - lines_out:
      - L23
      sources_out:
      - S6
      min_fault_a: 452.3578735938068
      sGroup: 3
    - lines_out:
      - L79
      sources_out:
      - S3
      min_fault_a: 452.0133279669344
      sGroup: 3
    - lines_out:
      - L49
      sources_out:
      - S3
      min_fault_a: 451.2504418422684
      sGroup: 3
    - lines_out:
      - L611
      sources_out:
      - S8
      min_fault_a: 450.9496300970149
      sGroup: 3
    - lines_out:
      - L1213
      sources_out:
      - S3
      min_fault_a: 449.4881952332649
      sGroup: 3
    - lines_out:
      - L1314
      sources_out:
      - S8
      min_fault_a: 449.21189114794373
      sGroup: 3
    - lines_out:
      - L612
      sources_out:
      - S3
      min_fault_a: 448.8729705999951
      sGroup: 3
    - lines_out: []
      sources_out:
      - S3
      min_fault_a: 448.5262130343401
      sGroup: 3
    - lines_out:
      - L910
      sources_out:
      - S3
      min_fault_a: 448.3669972517135
      sGroup: 3
    - lines_out:
      - L914
      sources_out: []
      min_fault_a: 447.0334032871013
      sGroup: 3
    - lines_out:
      - L613
      sources_out: []
      min_fault_a: 446.74922217789003
      sGroup: 3
    - lines_out:
      - L1011
      sources_out:
      - S8
      min_fault_a: 446.6719958022377
      sGroup: 3
    - lines_out:
      - L56
      sources_out:
      - S2
      min_fault_a: 445.19870899025466
      sGroup: 3
    - lines_out:
      - L49
      sources_out: []
      min_fault_a: 444.04178920393025
      sGroup: 3
    - lines_out:
      - L1213
      sources_out: []
      min_fault_a: 443.76705109045906
      sGroup: 3
    - lines_out:
      - L78
      sources_out:
      - S3
      min_fault_a: 443.44397685647743
      sGroup: 3
    - lines_out:
      - L612
      sources_out: []
      min_fault_a: 443.07660889032957
      sGroup: 3
    - lines_out:
      - L910
      sources_out: []
      min_fault_a: 443.0163179093665
      sGroup: 3
    - lines_out:
      - L79
      sources_out: []
      min_fault_a: 442.93219994593545
      sGroup: 3
    - lines_out: []
      sources_out: []
      min_fault_a: 442.73150697919635
      sGroup: 3
    - lines_out:
      - L12
      sources_out: []
      min_fault_a: 441.41999132482005
      sGroup: 3
    - lines_out:
      - L613
      sources_out:
      - S8
      min_fault_a: 439.842634044089
      sGroup: 3
    - lines_out:
      - L914
      sources_out:
      - S8
      min_fault_a: 438.83001307034834
      sGroup: 3
    - lines_out:
      - L47
      sources_out:
      - S8
      min_fault_a: 438.607080039856
      sGroup: 3
    - lines_out:
      - L45
      sources_out:
      - S6
      min_fault_a: 438.0398424549652
      sGroup: 3
    - lines_out:
      - L34
      sources_out: []
      min_fault_a: 437.66086185233974
      sGroup: 3
    - lines_out:
      - L12
      sources_out:
      - S6
      min_fault_a: 437.2943952486897
      sGroup: 3
    - lines_out:
      - L1213
      sources_out:
      - S8
      min_fault_a: 435.2070339167857
      sGroup: 3
    - lines_out:
      - L49
      sources_out:
      - S8
      min_fault_a: 435.13987574312563
      sGroup: 3
    - lines_out:
      - L612
      sources_out:
      - S8
      min_fault_a: 435.0346035912977
      sGroup: 3
    - lines_out: []
      sources_out:
      - S8
      min_fault_a: 434.26066592646885
      sGroup: 3
    - lines_out:
      - L78
      sources_out:
      - S8
      min_fault_a: 434.2606645335812
      sGroup: 3
    - lines_out:
      - L78
      sources_out: []
      min_fault_a: 434.26066453358004
      sGroup: 3
    - lines_out:
      - L910
      sources_out:
      - S8
      min_fault_a: 434.23197895755123
      sGroup: 3
    - lines_out:
      - L79
      sources_out:
      - S8
      min_fault_a: 433.18738781343035
      sGroup: 3
    - lines_out:
      - L24
      sources_out:
      - S6
      min_fault_a: 430.2373704289075
      sGroup: 3
    - lines_out:
      - L56
      sources_out:
      - S3
      min_fault_a: 427.9408594513242
      sGroup: 3
    - lines_out:
      - L56
      sources_out:
      - S8
      min_fault_a: 420.2111375280835
      sGroup: 3
    - lines_out:
      - L34
      sources_out:
      - S8
      min_fault_a: 418.1389422577748
      sGroup: 3
    - lines_out:
      - L47
      sources_out:
      - S6
      min_fault_a: 408.66446387775164
      sGroup: 4
    - lines_out:
      - L56
      sources_out: []
      min_fault_a: 406.9696728184031
      sGroup: 4
    - lines_out:
      - L56
      sources_out:
      - S6
      min_fault_a: 402.14975383261583
      sGroup: 4
    - lines_out:
      - L1314
      sources_out:
      - S6
      min_fault_a: 388.35353698448034
      sGroup: 4
    - lines_out:
      - L1011
      sources_out:
      - S6
      min_fault_a: 387.45354002177464
      sGroup: 4
    - lines_out:
      - L79
      sources_out:
      - S6
      min_fault_a: 387.302555387297
      sGroup: 4
    - lines_out:
      - L611
      sources_out:
      - S6
      min_fault_a: 386.6314892402242
      sGroup: 4
    - lines_out:
      - L613
      sources_out:
      - S6
      min_fault_a: 384.62287588842906
      sGroup: 4
    - lines_out:
      - L914
      sources_out:
      - S6
      min_fault_a: 384.3254266794975
      sGroup: 4
    - lines_out:
      - L1213
      sources_out:
      - S6
      min_fault_a: 383.7137938313349
      sGroup: 4
    - lines_out: []
      sources_out:
      - S6
      min_fault_a: 383.41265117467833
      sGroup: 4
    - lines_out:
      - L612
      sources_out:
      - S6
      min_fault_a: 383.32322184292116
      sGroup: 4
    - lines_out:
      - L910
      sources_out:
      - S6
      min_fault_a: 382.776709365074
      sGroup: 4
  R54:
    relay: R54
    width_a: 55.0
    groups:
    - sGroup: 1
      lower_a: 513.8079257127309
      upper_a: 568.8079257127309
      StrVal: 256.90396285636547
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 2
      lower_a: 458.80792571273093
      upper_a: 513.8079257127309
      StrVal: 229.40396285636547
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 3
      lower_a: 403.80792571273093
      upper_a: 458.80792571273093
      StrVal: 205.58405576365305
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 4
      lower_a: 348.80792571273093
      upper_a: 403.80792571273093
      StrVal: 205.58405576365305
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 5
      lower_a: 293.80792571273093
      upper_a: 348.80792571273093
      StrVal: 205.58405576365305
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 6
      lower_a: 238.80792571273093
      upper_a: 293.80792571273093
      StrVal: 205.58405576365305
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 7
      lower_a: 183.80792571273093
      upper_a: 238.80792571273093
      StrVal: 183.80792571273093
      TmMult: 0.025
      curve: standard inverse/IEC
    selection:
    - lines_out:
      - L56
      sources_out:
      - S6
      min_fault_a: 568.8079257127309
      sGroup: 1
    - lines_out:
      - L24
      sources_out:
      - S3
      min_fault_a: 544.3742976146117
      sGroup: 1
    - lines_out:
      - L24
      sources_out:
      - S6
      min_fault_a: 531.4422522477572
      sGroup: 1
    - lines_out:
      - L24
      sources_out:
      - S8
      min_fault_a: 527.9140664147277
      sGroup: 1
    - lines_out:
      - L34
      sources_out:
      - S8
      min_fault_a: 525.5506015941564
      sGroup: 1
    - lines_out:
      - L24
      sources_out:
      - S2
      min_fault_a: 524.1153892485745
      sGroup: 1
    - lines_out:
      - L34
      sources_out:
      - S6
      min_fault_a: 523.7840103775407
      sGroup: 1
    - lines_out:
      - L23
      sources_out:
      - S3
      min_fault_a: 523.3301895795272
      sGroup: 1
    - lines_out:
      - L34
      sources_out:
      - S2
      min_fault_a: 522.0472007921148
      sGroup: 1
    - lines_out:
      - L611
      sources_out:
      - S3
      min_fault_a: 521.3867860716433
      sGroup: 1
    - lines_out:
      - L47
      sources_out:
      - S3
      min_fault_a: 516.9373372225486
      sGroup: 1
    - lines_out:
      - L1314
      sources_out:
      - S3
      min_fault_a: 516.2630146287105
      sGroup: 1
    - lines_out:
      - L78
      sources_out:
      - S3
      min_fault_a: 513.8835457257298
      sGroup: 1
    - lines_out:
      - L56
      sources_out:
      - S3
      min_fault_a: 511.7094977814058
      sGroup: 2
    - lines_out:
      - L1011
      sources_out:
      - S3
      min_fault_a: 510.7346043448075
      sGroup: 2
    - lines_out:
      - L611
      sources_out:
      - S8
      min_fault_a: 507.72631159251495
      sGroup: 2
    - lines_out:
      - L1314
      sources_out:
      - S8
      min_fault_a: 502.78035435399454
      sGroup: 2
    - lines_out:
      - L914
      sources_out:
      - S3
      min_fault_a: 501.9978166122773
      sGroup: 2
    - lines_out:
      - L34
      sources_out:
      - S3
      min_fault_a: 501.90273711540937
      sGroup: 2
    - lines_out:
      - L611
      sources_out:
      - S2
      min_fault_a: 501.8913968464448
      sGroup: 2
    - lines_out:
      - L56
      sources_out:
      - S8
      min_fault_a: 500.9253205761245
      sGroup: 2
    - lines_out:
      - L47
      sources_out:
      - S2
      min_fault_a: 500.17883260326505
      sGroup: 2
    - lines_out:
      - L49
      sources_out:
      - S3
      min_fault_a: 498.62268018061
      sGroup: 2
    - lines_out:
      - L613
      sources_out:
      - S3
      min_fault_a: 498.27583458926085
      sGroup: 2
    - lines_out:
      - L1314
      sources_out:
      - S2
      min_fault_a: 497.2710090221217
      sGroup: 2
    - lines_out:
      - L1011
      sources_out:
      - S8
      min_fault_a: 496.96056037280874
      sGroup: 2
    - lines_out:
      - L34
      sources_out: []
      min_fault_a: 495.0805592227897
      sGroup: 2
    - lines_out:
      - L25
      sources_out:
      - S3
      min_fault_a: 494.7861977722714
      sGroup: 2
    - lines_out:
      - L78
      sources_out:
      - S2
      min_fault_a: 494.37544405043815
      sGroup: 2
    - lines_out:
      - L910
      sources_out:
      - S3
      min_fault_a: 493.9386345385458
      sGroup: 2
    - lines_out:
      - L78
      sources_out:
      - S6
      min_fault_a: 491.84340254075164
      sGroup: 2
    - lines_out:
      - L1011
      sources_out:
      - S2
      min_fault_a: 491.7845565523277
      sGroup: 2
    - lines_out:
      - L24
      sources_out: []
      min_fault_a: 490.7126197387282
      sGroup: 2
    - lines_out:
      - L612
      sources_out:
      - S3
      min_fault_a: 490.68086295931056
      sGroup: 2
    - lines_out:
      - L56
      sources_out:
      - S2
      min_fault_a: 489.9180755476272
      sGroup: 2
    - lines_out:
      - L47
      sources_out:
      - S6
      min_fault_a: 489.1225064155562
      sGroup: 2
    - lines_out:
      - L1213
      sources_out:
      - S3
      min_fault_a: 488.8933541395345
      sGroup: 2
    - lines_out:
      - L914
      sources_out:
      - S8
      min_fault_a: 488.44562949548947
      sGroup: 2
    - lines_out: []
      sources_out:
      - S3
      min_fault_a: 486.8863355483109
      sGroup: 2
    - lines_out:
      - L47
      sources_out:
      - S8
      min_fault_a: 484.905781130747
      sGroup: 2
    - lines_out:
      - L613
      sources_out:
      - S8
      min_fault_a: 483.91540514833844
      sGroup: 2
    - lines_out:
      - L914
      sources_out:
      - S2
      min_fault_a: 483.29964323964356
      sGroup: 2
    - lines_out:
      - L910
      sources_out:
      - S8
      min_fault_a: 480.27164735888
      sGroup: 2
    - lines_out:
      - L611
      sources_out:
      - S6
      min_fault_a: 479.98912361159836
      sGroup: 2
    - lines_out:
      - L49
      sources_out:
      - S8
      min_fault_a: 479.7215720424982
      sGroup: 2
    - lines_out:
      - L49
      sources_out:
      - S2
      min_fault_a: 479.55322533643516
      sGroup: 2
    - lines_out:
      - L611
      sources_out: []
      min_fault_a: 479.3128883583839
      sGroup: 2
    - lines_out:
      - L613
      sources_out:
      - S2
      min_fault_a: 479.2235115989335
      sGroup: 2
    - lines_out:
      - L79
      sources_out:
      - S3
      min_fault_a: 477.9823958634448
      sGroup: 2
    - lines_out:
      - L612
      sources_out:
      - S8
      min_fault_a: 476.24594361472873
      sGroup: 2
    - lines_out:
      - L1314
      sources_out:
      - S6
      min_fault_a: 475.5739273335844
      sGroup: 2
    - lines_out:
      - L910
      sources_out:
      - S2
      min_fault_a: 475.2187062017556
      sGroup: 2
    - lines_out:
      - L23
      sources_out:
      - S8
      min_fault_a: 475.1549089541322
      sGroup: 2
    - lines_out:
      - L47
      sources_out: []
      min_fault_a: 475.0454857081115
      sGroup: 2
    - lines_out:
      - L1213
      sources_out:
      - S8
      min_fault_a: 474.40345224488965
      sGroup: 2
    - lines_out:
      - L1314
      sources_out: []
      min_fault_a: 473.77559882098427
      sGroup: 2
    - lines_out:
      - L1011
      sources_out:
      - S6
      min_fault_a: 473.6177283580332
      sGroup: 2
    - lines_out:
      - L25
      sources_out:
      - S2
      min_fault_a: 473.0137884928624
      sGroup: 2
    - lines_out: []
      sources_out:
      - S8
      min_fault_a: 472.36988232163867
      sGroup: 2
    - lines_out:
      - L78
      sources_out: []
      min_fault_a: 472.369871649193
      sGroup: 2
    - lines_out:
      - L78
      sources_out:
      - S8
      min_fault_a: 472.3698716491925
      sGroup: 2
    - lines_out:
      - L612
      sources_out:
      - S2
      min_fault_a: 471.60922416999836
      sGroup: 2
    - lines_out:
      - L23
      sources_out:
      - S2
      min_fault_a: 470.13156937255576
      sGroup: 2
    - lines_out:
      - L1213
      sources_out:
      - S2
      min_fault_a: 469.9009267483183
      sGroup: 2
    - lines_out:
      - L914
      sources_out:
      - S6
      min_fault_a: 469.84983422021156
      sGroup: 2
    - lines_out:
      - L23
      sources_out:
      - S6
      min_fault_a: 469.543181507723
      sGroup: 2
    - lines_out:
      - L79
      sources_out:
      - S8
      min_fault_a: 469.53913596608066
      sGroup: 2
    - lines_out:
      - L613
      sources_out:
      - S6
      min_fault_a: 469.0248955065048
      sGroup: 2
    - lines_out:
      - L1011
      sources_out: []
      min_fault_a: 468.47882588789827
      sGroup: 2
    - lines_out: []
      sources_out:
      - S2
      min_fault_a: 467.97343812144385
      sGroup: 2
    - lines_out:
      - L910
      sources_out:
      - S6
      min_fault_a: 467.44277619522603
      sGroup: 2
    - lines_out:
      - L612
      sources_out:
      - S6
      min_fault_a: 466.1710326717641
      sGroup: 2
    - lines_out:
      - L25
      sources_out:
      - S8
      min_fault_a: 464.8394573789709
      sGroup: 2
    - lines_out:
      - L49
      sources_out:
      - S6
      min_fault_a: 464.8384091694139
      sGroup: 2
    - lines_out:
      - L1213
      sources_out:
      - S6
      min_fault_a: 464.7429816200334
      sGroup: 2
    - lines_out: []
      sources_out:
      - S6
      min_fault_a: 463.9325037632016
      sGroup: 2
    - lines_out:
      - L56
      sources_out: []
      min_fault_a: 461.1945512182022
      sGroup: 2
    - lines_out:
      - L914
      sources_out: []
      min_fault_a: 459.3659880102727
      sGroup: 2
    - lines_out:
      - L12
      sources_out:
      - S3
      min_fault_a: 458.98352581665324
      sGroup: 2
    - lines_out:
      - L79
      sources_out:
      - S2
      min_fault_a: 458.86599966368385
      sGroup: 2
    - lines_out:
      - L613
      sources_out: []
      min_fault_a: 457.2704105495161
      sGroup: 3
    - lines_out:
      - L49
      sources_out: []
      min_fault_a: 456.06525995662565
      sGroup: 3
    - lines_out:
      - L79
      sources_out:
      - S6
      min_fault_a: 454.8172469204761
      sGroup: 3
    - lines_out:
      - L910
      sources_out: []
      min_fault_a: 451.6976978729731
      sGroup: 3
    - lines_out:
      - L612
      sources_out: []
      min_fault_a: 450.0934784362206
      sGroup: 3
    - lines_out:
      - L1213
      sources_out: []
      min_fault_a: 448.24381883339606
      sGroup: 3
    - lines_out:
      - L25
      sources_out:
      - S6
      min_fault_a: 447.6441952559234
      sGroup: 3
    - lines_out: []
      sources_out: []
      min_fault_a: 446.42328796746
      sGroup: 3
    - lines_out:
      - L23
      sources_out: []
      min_fault_a: 445.49322987310495
      sGroup: 3
    - lines_out:
      - L25
      sources_out: []
      min_fault_a: 440.41484689326614
      sGroup: 3
    - lines_out:
      - L12
      sources_out:
      - S2
      min_fault_a: 438.71028437645407
      sGroup: 3
    - lines_out:
      - L79
      sources_out: []
      min_fault_a: 435.77455636409843
      sGroup: 3
    - lines_out:
      - L12
      sources_out:
      - S6
      min_fault_a: 435.3213006442484
      sGroup: 3
    - lines_out:
      - L12
      sources_out:
      - S8
      min_fault_a: 433.0320109548397
      sGroup: 3
    - lines_out:
      - L12
      sources_out: []
      min_fault_a: 398.6798399585567
      sGroup: 4
    - lines_out:
      - L24
      sources_out:
      - S1
      min_fault_a: 347.31204459855485
      sGroup: 5
    - lines_out:
      - L611
      sources_out:
      - S1
      min_fault_a: 267.70354007666185
      sGroup: 6
    - lines_out:
      - L34
      sources_out:
      - S1
      min_fault_a: 267.59006885831093
      sGroup: 6
    - lines_out:
      - L15
      sources_out:
      - S8
      min_fault_a: 266.56613797228
      sGroup: 6
    - lines_out:
      - L15
      sources_out:
      - S3
      min_fault_a: 263.67363911155354
      sGroup: 6
    - lines_out:
      - L1314
      sources_out:
      - S1
      min_fault_a: 259.468748476141
      sGroup: 6
    - lines_out:
      - L15
      sources_out:
      - S2
      min_fault_a: 258.5355216422816
      sGroup: 6
    - lines_out:
      - L15
      sources_out: []
      min_fault_a: 257.42574659680207
      sGroup: 6
    - lines_out:
      - L1011
      sources_out:
      - S1
      min_fault_a: 254.96806226350242
      sGroup: 6
    - lines_out:
      - L47
      sources_out:
      - S1
      min_fault_a: 254.48336375962177
      sGroup: 6
    - lines_out:
      - L613
      sources_out:
      - S1
      min_fault_a: 245.7967740559889
      sGroup: 6
    - lines_out:
      - L914
      sources_out:
      - S1
      min_fault_a: 243.98177745346823
      sGroup: 6
    - lines_out:
      - L49
      sources_out:
      - S1
      min_fault_a: 243.80797231677874
      sGroup: 6
    - lines_out:
      - L612
      sources_out:
      - S1
      min_fault_a: 238.82359588056445
      sGroup: 6
    - lines_out:
      - L910
      sources_out:
      - S1
      min_fault_a: 237.0196026554427
      sGroup: 7
    - lines_out:
      - L1213
      sources_out:
      - S1
      min_fault_a: 236.4848511137473
      sGroup: 7
    - lines_out: []
      sources_out:
      - S1
      min_fault_a: 234.75896460817097
      sGroup: 7
    - lines_out:
      - L12
      sources_out:
      - S1
      min_fault_a: 233.20253712785922
      sGroup: 7
    - lines_out:
      - L15
      sources_out:
      - S1
      min_fault_a: 233.18343569776061
      sGroup: 7
    - lines_out:
      - L78
      sources_out:
      - S1
      min_fault_a: 226.7343837921171
      sGroup: 7
    - lines_out:
      - L25
      sources_out:
      - S1
      min_fault_a: 225.5520863186418
      sGroup: 7
    - lines_out:
      - L79
      sources_out:
      - S1
      min_fault_a: 219.66914518166632
      sGroup: 7
    - lines_out:
      - L23
      sources_out:
      - S1
      min_fault_a: 218.9471329282333
      sGroup: 7
  R56:
    relay: R56
    width_a: 80.0
    groups:
    - sGroup: 1
      lower_a: 755.4560512350088
      upper_a: 835.4560512350088
      StrVal: 438.48886683762584
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 2
      lower_a: 675.4560512350088
      upper_a: 755.4560512350088
      StrVal: 438.48886683762584
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 3
      lower_a: 595.4560512350088
      upper_a: 675.4560512350088
      StrVal: 438.48886683762584
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 4
      lower_a: 515.4560512350088
      upper_a: 595.4560512350088
      StrVal: 438.48886683762584
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 5
      lower_a: 435.4560512350088
      upper_a: 515.4560512350088
      StrVal: 435.4560512350088
      TmMult: 0.025
      curve: standard inverse/IEC
    selection:
    - lines_out:
      - L79
      sources_out:
      - S6
      min_fault_a: 835.4560512350088
      sGroup: 1
    - lines_out:
      - L914
      sources_out:
      - S6
      min_fault_a: 807.6682424294797
      sGroup: 1
    - lines_out:
      - L1314
      sources_out:
      - S6
      min_fault_a: 799.3751024518695
      sGroup: 1
    - lines_out:
      - L47
      sources_out:
      - S6
      min_fault_a: 781.571814720443
      sGroup: 1
    - lines_out:
      - L1011
      sources_out:
      - S6
      min_fault_a: 777.0660285147931
      sGroup: 1
    - lines_out:
      - L910
      sources_out:
      - S6
      min_fault_a: 773.7603158149141
      sGroup: 1
    - lines_out:
      - L611
      sources_out:
      - S6
      min_fault_a: 769.2098158309122
      sGroup: 1
    - lines_out:
      - L49
      sources_out:
      - S6
      min_fault_a: 723.2260603364035
      sGroup: 2
    - lines_out:
      - L34
      sources_out:
      - S6
      min_fault_a: 723.0662847135052
      sGroup: 2
    - lines_out:
      - L24
      sources_out:
      - S6
      min_fault_a: 718.1967926146752
      sGroup: 2
    - lines_out:
      - L45
      sources_out:
      - S6
      min_fault_a: 709.8642344397175
      sGroup: 2
    - lines_out:
      - L78
      sources_out:
      - S6
      min_fault_a: 706.70213760465
      sGroup: 2
    - lines_out:
      - L613
      sources_out:
      - S6
      min_fault_a: 691.0809874176208
      sGroup: 2
    - lines_out:
      - L612
      sources_out:
      - S6
      min_fault_a: 678.043286819295
      sGroup: 2
    - lines_out:
      - L1213
      sources_out:
      - S6
      min_fault_a: 677.9071139977149
      sGroup: 2
    - lines_out: []
      sources_out:
      - S6
      min_fault_a: 672.5940292985265
      sGroup: 3
    - lines_out:
      - L79
      sources_out: []
      min_fault_a: 663.7439762652124
      sGroup: 3
    - lines_out:
      - L23
      sources_out:
      - S6
      min_fault_a: 662.5025932042895
      sGroup: 3
    - lines_out:
      - L12
      sources_out:
      - S6
      min_fault_a: 652.5903934925134
      sGroup: 3
    - lines_out:
      - L47
      sources_out:
      - S8
      min_fault_a: 650.8630218240171
      sGroup: 3
    - lines_out:
      - L79
      sources_out:
      - S2
      min_fault_a: 650.6378440243955
      sGroup: 3
    - lines_out:
      - L79
      sources_out:
      - S8
      min_fault_a: 646.2614025978135
      sGroup: 3
    - lines_out:
      - L25
      sources_out:
      - S6
      min_fault_a: 641.688105706665
      sGroup: 3
    - lines_out:
      - L79
      sources_out:
      - S3
      min_fault_a: 639.6571168111203
      sGroup: 3
    - lines_out:
      - L914
      sources_out: []
      min_fault_a: 633.7520794975782
      sGroup: 3
    - lines_out:
      - L914
      sources_out:
      - S8
      min_fault_a: 631.3930220223606
      sGroup: 3
    - lines_out:
      - L1314
      sources_out: []
      min_fault_a: 625.3695604834769
      sGroup: 3
    - lines_out:
      - L910
      sources_out:
      - S8
      min_fault_a: 621.4301460900467
      sGroup: 3
    - lines_out:
      - L1314
      sources_out:
      - S8
      min_fault_a: 619.6033899048454
      sGroup: 3
    - lines_out:
      - L1011
      sources_out:
      - S8
      min_fault_a: 613.451156361046
      sGroup: 3
    - lines_out:
      - L47
      sources_out: []
      min_fault_a: 612.475602645186
      sGroup: 3
    - lines_out:
      - L1011
      sources_out: []
      min_fault_a: 606.8317853972093
      sGroup: 3
    - lines_out:
      - L910
      sources_out: []
      min_fault_a: 602.561143472442
      sGroup: 3
    - lines_out:
      - L914
      sources_out:
      - S2
      min_fault_a: 600.7940941698104
      sGroup: 3
    - lines_out:
      - L611
      sources_out: []
      min_fault_a: 599.4171087139266
      sGroup: 3
    - lines_out:
      - L1314
      sources_out:
      - S2
      min_fault_a: 598.7959410850021
      sGroup: 3
    - lines_out:
      - L47
      sources_out:
      - S3
      min_fault_a: 597.7410332929715
      sGroup: 3
    - lines_out:
      - L49
      sources_out:
      - S8
      min_fault_a: 597.7243500347713
      sGroup: 3
    - lines_out:
      - L611
      sources_out:
      - S8
      min_fault_a: 597.4544369724132
      sGroup: 3
    - lines_out:
      - L34
      sources_out:
      - S8
      min_fault_a: 596.6713054949852
      sGroup: 3
    - lines_out:
      - L47
      sources_out:
      - S2
      min_fault_a: 591.9002242122594
      sGroup: 4
    - lines_out:
      - L24
      sources_out:
      - S8
      min_fault_a: 588.8152678927017
      sGroup: 4
    - lines_out:
      - L1314
      sources_out:
      - S3
      min_fault_a: 585.7462216735008
      sGroup: 4
    - lines_out:
      - L910
      sources_out:
      - S2
      min_fault_a: 585.0598105722596
      sGroup: 4
    - lines_out:
      - L45
      sources_out:
      - S8
      min_fault_a: 583.2170799953639
      sGroup: 4
    - lines_out:
      - L914
      sources_out:
      - S3
      min_fault_a: 582.8023916840295
      sGroup: 4
    - lines_out:
      - L1011
      sources_out:
      - S2
      min_fault_a: 576.8248034302388
      sGroup: 4
    - lines_out:
      - L611
      sources_out:
      - S2
      min_fault_a: 574.0093295784546
      sGroup: 4
    - lines_out:
      - L613
      sources_out:
      - S8
      min_fault_a: 569.9833670140237
      sGroup: 4
    - lines_out:
      - L78
      sources_out:
      - S2
      min_fault_a: 569.1439146521084
      sGroup: 4
    - lines_out:
      - L45
      sources_out:
      - S2
      min_fault_a: 569.0246946750407
      sGroup: 4
    - lines_out:
      - L34
      sources_out: []
      min_fault_a: 568.0555183304665
      sGroup: 4
    - lines_out:
      - L49
      sources_out:
      - S2
      min_fault_a: 566.2178657847385
      sGroup: 4
    - lines_out:
      - L611
      sources_out:
      - S3
      min_fault_a: 563.3797511817459
      sGroup: 4
    - lines_out:
      - L910
      sources_out:
      - S3
      min_fault_a: 562.391664521395
      sGroup: 4
    - lines_out:
      - L34
      sources_out:
      - S2
      min_fault_a: 561.6426442795013
      sGroup: 4
    - lines_out:
      - L49
      sources_out: []
      min_fault_a: 559.72830187611
      sGroup: 4
    - lines_out:
      - L24
      sources_out: []
      min_fault_a: 559.1532556261781
      sGroup: 4
    - lines_out:
      - L1011
      sources_out:
      - S3
      min_fault_a: 558.5605256029568
      sGroup: 4
    - lines_out:
      - L1213
      sources_out:
      - S8
      min_fault_a: 558.4351570887206
      sGroup: 4
    - lines_out:
      - L612
      sources_out:
      - S8
      min_fault_a: 557.8501919928857
      sGroup: 4
    - lines_out:
      - L45
      sources_out:
      - S3
      min_fault_a: 554.5305645299898
      sGroup: 4
    - lines_out: []
      sources_out:
      - S8
      min_fault_a: 553.9197383805868
      sGroup: 4
    - lines_out:
      - L78
      sources_out:
      - S8
      min_fault_a: 553.9197239441123
      sGroup: 4
    - lines_out:
      - L78
      sources_out: []
      min_fault_a: 553.9197239441122
      sGroup: 4
    - lines_out:
      - L24
      sources_out:
      - S2
      min_fault_a: 550.1053178600889
      sGroup: 4
    - lines_out:
      - L45
      sources_out: []
      min_fault_a: 549.2886148340594
      sGroup: 4
    - lines_out:
      - L24
      sources_out:
      - S3
      min_fault_a: 546.5433588290549
      sGroup: 4
    - lines_out:
      - L23
      sources_out:
      - S2
      min_fault_a: 543.787046962739
      sGroup: 4
    - lines_out:
      - L613
      sources_out:
      - S2
      min_fault_a: 542.2741913869547
      sGroup: 4
    - lines_out:
      - L23
      sources_out:
      - S8
      min_fault_a: 541.4533265755903
      sGroup: 4
    - lines_out:
      - L1213
      sources_out:
      - S2
      min_fault_a: 539.5459299644567
      sGroup: 4
    - lines_out:
      - L612
      sources_out:
      - S2
      min_fault_a: 538.1214834130739
      sGroup: 4
    - lines_out: []
      sources_out:
      - S2
      min_fault_a: 537.7415874921782
      sGroup: 4
    - lines_out:
      - L78
      sources_out:
      - S3
      min_fault_a: 536.6856361503691
      sGroup: 4
    - lines_out:
      - L613
      sources_out: []
      min_fault_a: 535.986959761749
      sGroup: 4
    - lines_out:
      - L49
      sources_out:
      - S3
      min_fault_a: 535.1505981171005
      sGroup: 4
    - lines_out:
      - L25
      sources_out:
      - S8
      min_fault_a: 531.6306999943096
      sGroup: 4
    - lines_out:
      - L1213
      sources_out: []
      min_fault_a: 526.4628621952645
      sGroup: 4
    - lines_out:
      - L612
      sources_out: []
      min_fault_a: 526.4367460575885
      sGroup: 4
    - lines_out:
      - L12
      sources_out:
      - S8
      min_fault_a: 526.2659431970056
      sGroup: 4
    - lines_out: []
      sources_out: []
      min_fault_a: 523.1642926981186
      sGroup: 4
    - lines_out:
      - L23
      sources_out:
      - S3
      min_fault_a: 523.0414951082237
      sGroup: 4
    - lines_out:
      - L613
      sources_out:
      - S3
      min_fault_a: 516.6453650469556
      sGroup: 4
    - lines_out:
      - L34
      sources_out:
      - S3
      min_fault_a: 514.0207588668776
      sGroup: 5
    - lines_out:
      - L1213
      sources_out:
      - S3
      min_fault_a: 513.2261239540093
      sGroup: 5
    - lines_out:
      - L612
      sources_out:
      - S3
      min_fault_a: 512.5205952123001
      sGroup: 5
    - lines_out: []
      sources_out:
      - S3
      min_fault_a: 511.9616284021042
      sGroup: 5
    - lines_out:
      - L23
      sources_out: []
      min_fault_a: 509.79899947358916
      sGroup: 5
    - lines_out:
      - L25
      sources_out:
      - S2
      min_fault_a: 501.23156910161333
      sGroup: 5
    - lines_out:
      - L12
      sources_out: []
      min_fault_a: 500.5627972178033
      sGroup: 5
    - lines_out:
      - L12
      sources_out:
      - S2
      min_fault_a: 499.6348053546276
      sGroup: 5
    - lines_out:
      - L25
      sources_out:
      - S3
      min_fault_a: 499.22216696286245
      sGroup: 5
    - lines_out:
      - L25
      sources_out: []
      min_fault_a: 497.4716169510021
      sGroup: 5
    - lines_out:
      - L12
      sources_out:
      - S3
      min_fault_a: 493.41682071352915
      sGroup: 5
    - lines_out:
      - L15
      sources_out:
      - S6
      min_fault_a: 470.88458373701803
      sGroup: 5
  R611:
    relay: R611
    width_a: 100.0
    groups:
    - sGroup: 1
      lower_a: 903.6726833413642
      upper_a: 1003.6726833413642
      StrVal: 451.8363416706821
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 2
      lower_a: 803.6726833413642
      upper_a: 903.6726833413642
      StrVal: 401.8363416706821
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 3
      lower_a: 703.6726833413642
      upper_a: 803.6726833413642
      StrVal: 355.5926351555362
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 4
      lower_a: 603.6726833413642
      upper_a: 703.6726833413642
      StrVal: 355.5926351555362
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 5
      lower_a: 503.6726833413642
      upper_a: 603.6726833413642
      StrVal: 355.5926351555362
      TmMult: 0.025
      curve: standard inverse/IEC
    selection:
    - lines_out:
      - L910
      sources_out:
      - S6
      min_fault_a: 1003.6726833413642
      sGroup: 1
    - lines_out:
      - L1011
      sources_out:
      - S6
      min_fault_a: 943.44024064665
      sGroup: 1
    - lines_out:
      - L910
      sources_out: []
      min_fault_a: 829.066190566371
      sGroup: 2
    - lines_out:
      - L910
      sources_out:
      - S2
      min_fault_a: 795.4000324034932
      sGroup: 3
    - lines_out:
      - L910
      sources_out:
      - S3
      min_fault_a: 781.7321872796718
      sGroup: 3
    - lines_out:
      - L910
      sources_out:
      - S8
      min_fault_a: 779.7595424494743
      sGroup: 3
    - lines_out:
      - L1011
      sources_out: []
      min_fault_a: 777.5429614273813
      sGroup: 3
    - lines_out:
      - L1011
      sources_out:
      - S2
      min_fault_a: 752.6628785731363
      sGroup: 3
    - lines_out:
      - L910
      sources_out:
      - S1
      min_fault_a: 743.5550625228082
      sGroup: 3
    - lines_out:
      - L1011
      sources_out:
      - S3
      min_fault_a: 740.1377189507135
      sGroup: 3
    - lines_out:
      - L1011
      sources_out:
      - S8
      min_fault_a: 735.516426955869
      sGroup: 3
    - lines_out:
      - L79
      sources_out:
      - S6
      min_fault_a: 722.0974932395463
      sGroup: 3
    - lines_out:
      - L1011
      sources_out:
      - S1
      min_fault_a: 702.492136054681
      sGroup: 4
    - lines_out:
      - L47
      sources_out:
      - S6
      min_fault_a: 697.1220996677835
      sGroup: 4
    - lines_out:
      - L78
      sources_out:
      - S6
      min_fault_a: 680.2464301349603
      sGroup: 4
    - lines_out:
      - L45
      sources_out:
      - S6
      min_fault_a: 660.6370303263402
      sGroup: 4
    - lines_out:
      - L24
      sources_out:
      - S6
      min_fault_a: 643.6379707936312
      sGroup: 4
    - lines_out:
      - L49
      sources_out:
      - S6
      min_fault_a: 641.6439498004344
      sGroup: 4
    - lines_out: []
      sources_out:
      - S6
      min_fault_a: 634.9855921169406
      sGroup: 4
    - lines_out:
      - L34
      sources_out:
      - S6
      min_fault_a: 634.0159940901851
      sGroup: 4
    - lines_out:
      - L612
      sources_out:
      - S6
      min_fault_a: 630.9557657624773
      sGroup: 4
    - lines_out:
      - L1213
      sources_out:
      - S6
      min_fault_a: 630.7539381201233
      sGroup: 4
    - lines_out:
      - L23
      sources_out:
      - S6
      min_fault_a: 630.6720747161564
      sGroup: 4
    - lines_out:
      - L1314
      sources_out:
      - S8
      min_fault_a: 626.2607033346945
      sGroup: 4
    - lines_out:
      - L1314
      sources_out:
      - S1
      min_fault_a: 624.0749387296485
      sGroup: 4
    - lines_out:
      - L613
      sources_out:
      - S6
      min_fault_a: 620.928707024433
      sGroup: 4
    - lines_out:
      - L1314
      sources_out:
      - S3
      min_fault_a: 620.0667029049067
      sGroup: 4
    - lines_out:
      - L25
      sources_out:
      - S6
      min_fault_a: 616.7040991894007
      sGroup: 4
    - lines_out:
      - L79
      sources_out:
      - S1
      min_fault_a: 612.2927330489072
      sGroup: 4
    - lines_out:
      - L1314
      sources_out:
      - S2
      min_fault_a: 610.6308306575274
      sGroup: 4
    - lines_out:
      - L1314
      sources_out: []
      min_fault_a: 608.8440012376109
      sGroup: 4
    - lines_out:
      - L12
      sources_out:
      - S6
      min_fault_a: 607.6480926977523
      sGroup: 4
    - lines_out:
      - L49
      sources_out:
      - S1
      min_fault_a: 602.403862439182
      sGroup: 5
    - lines_out:
      - L34
      sources_out:
      - S1
      min_fault_a: 601.4772582279925
      sGroup: 5
    - lines_out:
      - L24
      sources_out:
      - S1
      min_fault_a: 601.3703770422521
      sGroup: 5
    - lines_out:
      - L1213
      sources_out:
      - S1
      min_fault_a: 598.845007729448
      sGroup: 5
    - lines_out:
      - L613
      sources_out:
      - S1
      min_fault_a: 597.2164621311061
      sGroup: 5
    - lines_out: []
      sources_out:
      - S1
      min_fault_a: 596.9738294476737
      sGroup: 5
    - lines_out:
      - L47
      sources_out:
      - S1
      min_fault_a: 596.9597081250118
      sGroup: 5
    - lines_out:
      - L45
      sources_out:
      - S1
      min_fault_a: 595.6879046098716
      sGroup: 5
    - lines_out:
      - L47
      sources_out:
      - S8
      min_fault_a: 595.0535386209168
      sGroup: 5
    - lines_out:
      - L79
      sources_out:
      - S8
      min_fault_a: 594.8781518032482
      sGroup: 5
    - lines_out:
      - L12
      sources_out:
      - S1
      min_fault_a: 594.7163201187593
      sGroup: 5
    - lines_out:
      - L15
      sources_out:
      - S1
      min_fault_a: 594.7138293055256
      sGroup: 5
    - lines_out:
      - L79
      sources_out: []
      min_fault_a: 593.7451795184866
      sGroup: 5
    - lines_out:
      - L23
      sources_out:
      - S1
      min_fault_a: 593.2495569322533
      sGroup: 5
    - lines_out:
      - L79
      sources_out:
      - S3
      min_fault_a: 592.6483159234048
      sGroup: 5
    - lines_out:
      - L49
      sources_out:
      - S8
      min_fault_a: 592.3550153307513
      sGroup: 5
    - lines_out:
      - L34
      sources_out:
      - S8
      min_fault_a: 592.2965314057324
      sGroup: 5
    - lines_out:
      - L24
      sources_out:
      - S8
      min_fault_a: 591.8630209408567
      sGroup: 5
    - lines_out:
      - L613
      sources_out:
      - S8
      min_fault_a: 591.317493176434
      sGroup: 5
    - lines_out:
      - L45
      sources_out:
      - S8
      min_fault_a: 591.2073349046565
      sGroup: 5
    - lines_out:
      - L79
      sources_out:
      - S2
      min_fault_a: 590.7958199215328
      sGroup: 5
    - lines_out:
      - L25
      sources_out:
      - S1
      min_fault_a: 590.7113250797202
      sGroup: 5
    - lines_out:
      - L1213
      sources_out:
      - S8
      min_fault_a: 590.6040701498783
      sGroup: 5
    - lines_out:
      - L78
      sources_out:
      - S3
      min_fault_a: 589.2872030641458
      sGroup: 5
    - lines_out:
      - L45
      sources_out:
      - S3
      min_fault_a: 589.238281976195
      sGroup: 5
    - lines_out: []
      sources_out:
      - S8
      min_fault_a: 587.9626371120959
      sGroup: 5
    - lines_out:
      - L78
      sources_out: []
      min_fault_a: 587.9626338153927
      sGroup: 5
    - lines_out:
      - L78
      sources_out:
      - S8
      min_fault_a: 587.9626338153894
      sGroup: 5
    - lines_out:
      - L12
      sources_out:
      - S8
      min_fault_a: 587.9440296099493
      sGroup: 5
    - lines_out:
      - L24
      sources_out:
      - S3
      min_fault_a: 586.968109722093
      sGroup: 5
    - lines_out:
      - L612
      sources_out:
      - S1
      min_fault_a: 586.7385813178063
      sGroup: 5
    - lines_out:
      - L23
      sources_out:
      - S3
      min_fault_a: 586.2267385061912
      sGroup: 5
    - lines_out:
      - L23
      sources_out:
      - S8
      min_fault_a: 586.1072732264485
      sGroup: 5
    - lines_out:
      - L49
      sources_out: []
      min_fault_a: 585.7747453004073
      sGroup: 5
    - lines_out:
      - L613
      sources_out:
      - S3
      min_fault_a: 585.6968710048578
      sGroup: 5
    - lines_out:
      - L56
      sources_out:
      - S1
      min_fault_a: 585.5820970223085
      sGroup: 5
    - lines_out:
      - L49
      sources_out:
      - S3
      min_fault_a: 585.2873669964463
      sGroup: 5
    - lines_out:
      - L1213
      sources_out:
      - S3
      min_fault_a: 584.9204841802174
      sGroup: 5
    - lines_out:
      - L34
      sources_out: []
      min_fault_a: 584.554961688218
      sGroup: 5
    - lines_out:
      - L78
      sources_out:
      - S2
      min_fault_a: 584.5126966126263
      sGroup: 5
    - lines_out:
      - L24
      sources_out: []
      min_fault_a: 584.196987576757
      sGroup: 5
    - lines_out:
      - L1213
      sources_out: []
      min_fault_a: 583.0718275421838
      sGroup: 5
    - lines_out:
      - L49
      sources_out:
      - S2
      min_fault_a: 583.0484466079481
      sGroup: 5
    - lines_out:
      - L914
      sources_out:
      - S8
      min_fault_a: 582.755187038615
      sGroup: 5
    - lines_out: []
      sources_out:
      - S3
      min_fault_a: 582.3154583152805
      sGroup: 5
    - lines_out:
      - L34
      sources_out:
      - S2
      min_fault_a: 582.015391755209
      sGroup: 5
    - lines_out:
      - L613
      sources_out: []
      min_fault_a: 581.8290027129452
      sGroup: 5
    - lines_out:
      - L34
      sources_out:
      - S3
      min_fault_a: 581.7034891419077
      sGroup: 5
    - lines_out:
      - L12
      sources_out: []
      min_fault_a: 581.4784073820562
      sGroup: 5
    - lines_out:
      - L914
      sources_out:
      - S1
      min_fault_a: 581.3162259273828
      sGroup: 5
    - lines_out:
      - L1213
      sources_out:
      - S2
      min_fault_a: 581.2823769555642
      sGroup: 5
    - lines_out: []
      sources_out: []
      min_fault_a: 581.1595276842539
      sGroup: 5
    - lines_out:
      - L613
      sources_out:
      - S2
      min_fault_a: 580.8851391232075
      sGroup: 5
    - lines_out:
      - L24
      sources_out:
      - S2
      min_fault_a: 580.52259163912
      sGroup: 5
    - lines_out:
      - L47
      sources_out: []
      min_fault_a: 580.46771146245
      sGroup: 5
    - lines_out:
      - L12
      sources_out:
      - S3
      min_fault_a: 580.3109938867475
      sGroup: 5
    - lines_out:
      - L45
      sources_out:
      - S2
      min_fault_a: 580.152351932755
      sGroup: 5
    - lines_out:
      - L25
      sources_out:
      - S8
      min_fault_a: 579.9782375951198
      sGroup: 5
    - lines_out:
      - L15
      sources_out: []
      min_fault_a: 579.5670850864623
      sGroup: 5
    - lines_out:
      - L612
      sources_out:
      - S8
      min_fault_a: 579.185142825936
      sGroup: 5
    - lines_out:
      - L47
      sources_out:
      - S3
      min_fault_a: 579.1287676439026
      sGroup: 5
    - lines_out: []
      sources_out:
      - S2
      min_fault_a: 579.1055051663003
      sGroup: 5
    - lines_out:
      - L25
      sources_out:
      - S3
      min_fault_a: 579.0966533927462
      sGroup: 5
    - lines_out:
      - L45
      sources_out: []
      min_fault_a: 578.9835523710163
      sGroup: 5
    - lines_out:
      - L23
      sources_out: []
      min_fault_a: 578.5988697159447
      sGroup: 5
    - lines_out:
      - L25
      sources_out:
      - S2
      min_fault_a: 577.4289223184976
      sGroup: 5
    - lines_out:
      - L47
      sources_out:
      - S2
      min_fault_a: 577.370410592129
      sGroup: 5
    - lines_out:
      - L12
      sources_out:
      - S2
      min_fault_a: 577.1930507714151
      sGroup: 5
    - lines_out:
      - L914
      sources_out:
      - S3
      min_fault_a: 576.7511717551366
      sGroup: 5
    - lines_out:
      - L23
      sources_out:
      - S2
      min_fault_a: 575.8964035445396
      sGroup: 5
    - lines_out:
      - L56
      sources_out: []
      min_fault_a: 575.8530799133146
      sGroup: 5
    - lines_out:
      - L15
      sources_out:
      - S8
      min_fault_a: 575.8500089430869
      sGroup: 5
    - lines_out:
      - L25
      sources_out: []
      min_fault_a: 574.9201612215235
      sGroup: 5
    - lines_out:
      - L1314
      sources_out:
      - S6
      min_fault_a: 573.7840278527315
      sGroup: 5
    - lines_out:
      - L612
      sources_out:
      - S3
      min_fault_a: 573.6815774488766
      sGroup: 5
    - lines_out:
      - L612
      sources_out: []
      min_fault_a: 571.3438323924257
      sGroup: 5
    - lines_out:
      - L56
      sources_out:
      - S2
      min_fault_a: 570.8364116350799
      sGroup: 5
    - lines_out:
      - L612
      sources_out:
      - S2
      min_fault_a: 569.8332746558965
      sGroup: 5
    - lines_out:
      - L56
      sources_out:
      - S8
      min_fault_a: 569.5204211503167
      sGroup: 5
    - lines_out:
      - L914
      sources_out:
      - S6
      min_fault_a: 569.303397853001
      sGroup: 5
    - lines_out:
      - L914
      sources_out:
      - S2
      min_fault_a: 567.1228184324049
      sGroup: 5
    - lines_out:
      - L56
      sources_out:
      - S3
      min_fault_a: 566.449392694261
      sGroup: 5
    - lines_out:
      - L914
      sources_out: []
      min_fault_a: 565.029016158792
      sGroup: 5
    - lines_out:
      - L15
      sources_out:
      - S2
      min_fault_a: 564.9574933858049
      sGroup: 5
    - lines_out:
      - L15
      sources_out:
      - S3
      min_fault_a: 563.3020653924709
      sGroup: 5
    - lines_out:
      - L78
      sources_out:
      - S1
      min_fault_a: 555.1868372700228
      sGroup: 5
    - lines_out:
      - L15
      sources_out:
      - S6
      min_fault_a: 509.1259342742269
      sGroup: 5
  R612:
    relay: R612
    width_a: 100.0
    groups:
    - sGroup: 1
      lower_a: 910.5475055706934
      upper_a: 1010.5475055706934
      StrVal: 455.2737527853467
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 2
      lower_a: 710.5475055706934
      upper_a: 810.5475055706934
      StrVal: 355.2737527853467
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 3
      lower_a: 610.5475055706934
      upper_a: 710.5475055706934
      StrVal: 334.2305163056065
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 4
      lower_a: 510.5475055706934
      upper_a: 610.5475055706934
      StrVal: 334.2305163056065
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 5
      lower_a: 410.5475055706934
      upper_a: 510.5475055706934
      StrVal: 334.2305163056065
      TmMult: 0.025
      curve: standard inverse/IEC
    selection:
    - lines_out:
      - L1213
      sources_out:
      - S6
      min_fault_a: 1010.5475055706934
      sGroup: 1
    - lines_out:
      - L1213
      sources_out: []
      min_fault_a: 797.7810850679668
      sGroup: 2
    - lines_out:
      - L1213
      sources_out:
      - S8
      min_fault_a: 781.591980103831
      sGroup: 2
    - lines_out:
      - L1213
      sources_out:
      - S2
      min_fault_a: 768.245805103532
      sGroup: 2
    - lines_out:
      - L1213
      sources_out:
      - S3
      min_fault_a: 757.6992379390605
      sGroup: 2
    - lines_out:
      - L1213
      sources_out:
      - S1
      min_fault_a: 740.0743306850756
      sGroup: 2
    - lines_out:
      - L914
      sources_out:
      - S6
      min_fault_a: 722.3839581460818
      sGroup: 2
    - lines_out:
      - L613
      sources_out:
      - S6
      min_fault_a: 700.1083729713341
      sGroup: 3
    - lines_out:
      - L1314
      sources_out:
      - S6
      min_fault_a: 694.935363737244
      sGroup: 3
    - lines_out:
      - L79
      sources_out:
      - S6
      min_fault_a: 660.7090622231286
      sGroup: 3
    - lines_out:
      - L78
      sources_out:
      - S6
      min_fault_a: 649.0788431285039
      sGroup: 3
    - lines_out:
      - L47
      sources_out:
      - S6
      min_fault_a: 643.7581914592544
      sGroup: 3
    - lines_out:
      - L45
      sources_out:
      - S6
      min_fault_a: 635.6945416660217
      sGroup: 3
    - lines_out:
      - L23
      sources_out:
      - S6
      min_fault_a: 615.7167101489259
      sGroup: 3
    - lines_out:
      - L910
      sources_out:
      - S6
      min_fault_a: 615.6436628865903
      sGroup: 3
    - lines_out: []
      sources_out:
      - S6
      min_fault_a: 615.3383375754958
      sGroup: 3
    - lines_out:
      - L1011
      sources_out:
      - S6
      min_fault_a: 606.1965847966555
      sGroup: 4
    - lines_out:
      - L613
      sources_out:
      - S1
      min_fault_a: 606.0467159004473
      sGroup: 4
    - lines_out:
      - L24
      sources_out:
      - S6
      min_fault_a: 603.9369515399934
      sGroup: 4
    - lines_out:
      - L49
      sources_out:
      - S6
      min_fault_a: 600.1653165573344
      sGroup: 4
    - lines_out:
      - L914
      sources_out: []
      min_fault_a: 599.6510218753093
      sGroup: 4
    - lines_out:
      - L613
      sources_out:
      - S8
      min_fault_a: 595.0151074522776
      sGroup: 4
    - lines_out:
      - L611
      sources_out:
      - S6
      min_fault_a: 594.0514955933952
      sGroup: 4
    - lines_out:
      - L25
      sources_out:
      - S6
      min_fault_a: 593.0673485504167
      sGroup: 4
    - lines_out:
      - L34
      sources_out:
      - S6
      min_fault_a: 591.5845623223231
      sGroup: 4
    - lines_out:
      - L613
      sources_out:
      - S3
      min_fault_a: 590.889494037826
      sGroup: 4
    - lines_out:
      - L613
      sources_out: []
      min_fault_a: 590.002278806002
      sGroup: 4
    - lines_out:
      - L12
      sources_out:
      - S6
      min_fault_a: 587.851379903671
      sGroup: 4
    - lines_out:
      - L613
      sources_out:
      - S2
      min_fault_a: 587.3178058236198
      sGroup: 4
    - lines_out:
      - L914
      sources_out:
      - S2
      min_fault_a: 577.7188597638099
      sGroup: 4
    - lines_out:
      - L1314
      sources_out: []
      min_fault_a: 572.6434938753902
      sGroup: 4
    - lines_out:
      - L914
      sources_out:
      - S3
      min_fault_a: 563.1691250887815
      sGroup: 4
    - lines_out:
      - L914
      sources_out:
      - S8
      min_fault_a: 558.5070811534608
      sGroup: 4
    - lines_out:
      - L1314
      sources_out:
      - S2
      min_fault_a: 553.8525409280829
      sGroup: 4
    - lines_out:
      - L47
      sources_out: []
      min_fault_a: 551.7494754745413
      sGroup: 4
    - lines_out:
      - L1314
      sources_out:
      - S3
      min_fault_a: 542.7892380042227
      sGroup: 4
    - lines_out:
      - L47
      sources_out:
      - S8
      min_fault_a: 540.6004647485494
      sGroup: 4
    - lines_out:
      - L1314
      sources_out:
      - S8
      min_fault_a: 536.0829479496294
      sGroup: 4
    - lines_out:
      - L45
      sources_out: []
      min_fault_a: 535.6110559016369
      sGroup: 4
    - lines_out:
      - L47
      sources_out:
      - S2
      min_fault_a: 534.7714493084596
      sGroup: 4
    - lines_out:
      - L45
      sources_out:
      - S8
      min_fault_a: 534.7526102904369
      sGroup: 4
    - lines_out:
      - L79
      sources_out: []
      min_fault_a: 528.7806015515393
      sGroup: 4
    - lines_out:
      - L47
      sources_out:
      - S3
      min_fault_a: 522.3653081787463
      sGroup: 4
    - lines_out: []
      sources_out:
      - S8
      min_fault_a: 519.7398223821295
      sGroup: 4
    - lines_out:
      - L78
      sources_out:
      - S8
      min_fault_a: 519.7398032003788
      sGroup: 4
    - lines_out:
      - L78
      sources_out: []
      min_fault_a: 519.7398032003761
      sGroup: 4
    - lines_out:
      - L914
      sources_out:
      - S1
      min_fault_a: 517.9068309407056
      sGroup: 4
    - lines_out: []
      sources_out: []
      min_fault_a: 515.9296221129621
      sGroup: 4
    - lines_out:
      - L45
      sources_out:
      - S2
      min_fault_a: 515.7443033956839
      sGroup: 4
    - lines_out:
      - L23
      sources_out:
      - S8
      min_fault_a: 513.5895465822875
      sGroup: 4
    - lines_out:
      - L79
      sources_out:
      - S8
      min_fault_a: 512.1019852638867
      sGroup: 4
    - lines_out:
      - L79
      sources_out:
      - S2
      min_fault_a: 511.3521168690875
      sGroup: 4
    - lines_out:
      - L24
      sources_out: []
      min_fault_a: 511.11700951728506
      sGroup: 4
    - lines_out:
      - L23
      sources_out: []
      min_fault_a: 510.9935727698677
      sGroup: 4
    - lines_out:
      - L15
      sources_out:
      - S6
      min_fault_a: 509.9549706591081
      sGroup: 5
    - lines_out:
      - L45
      sources_out:
      - S3
      min_fault_a: 506.4262111515241
      sGroup: 5
    - lines_out:
      - L12
      sources_out: []
      min_fault_a: 504.0291215050786
      sGroup: 5
    - lines_out:
      - L79
      sources_out:
      - S3
      min_fault_a: 502.4913364027212
      sGroup: 5
    - lines_out:
      - L24
      sources_out:
      - S8
      min_fault_a: 502.06250622452706
      sGroup: 5
    - lines_out:
      - L49
      sources_out: []
      min_fault_a: 499.14825399754176
      sGroup: 5
    - lines_out:
      - L12
      sources_out:
      - S8
      min_fault_a: 497.78442331485144
      sGroup: 5
    - lines_out: []
      sources_out:
      - S2
      min_fault_a: 496.58362375176023
      sGroup: 5
    - lines_out:
      - L611
      sources_out:
      - S1
      min_fault_a: 496.366289241108
      sGroup: 5
    - lines_out:
      - L78
      sources_out:
      - S2
      min_fault_a: 495.97941846637906
      sGroup: 5
    - lines_out:
      - L1314
      sources_out:
      - S1
      min_fault_a: 495.8107489062838
      sGroup: 5
    - lines_out:
      - L34
      sources_out: []
      min_fault_a: 495.61723687144007
      sGroup: 5
    - lines_out:
      - L24
      sources_out:
      - S2
      min_fault_a: 495.03795531500094
      sGroup: 5
    - lines_out:
      - L49
      sources_out:
      - S8
      min_fault_a: 494.9383610531071
      sGroup: 5
    - lines_out:
      - L910
      sources_out: []
      min_fault_a: 494.46051802516473
      sGroup: 5
    - lines_out:
      - L23
      sources_out:
      - S2
      min_fault_a: 493.461127643962
      sGroup: 5
    - lines_out:
      - L1011
      sources_out:
      - S1
      min_fault_a: 488.70439061890147
      sGroup: 5
    - lines_out:
      - L611
      sources_out:
      - S8
      min_fault_a: 487.0409109126896
      sGroup: 5
    - lines_out:
      - L24
      sources_out:
      - S3
      min_fault_a: 486.3664018826102
      sGroup: 5
    - lines_out:
      - L23
      sources_out:
      - S3
      min_fault_a: 485.4485176234103
      sGroup: 5
    - lines_out:
      - L79
      sources_out:
      - S1
      min_fault_a: 485.0873409992351
      sGroup: 5
    - lines_out:
      - L34
      sources_out:
      - S8
      min_fault_a: 484.5191350449583
      sGroup: 5
    - lines_out:
      - L25
      sources_out:
      - S8
      min_fault_a: 484.4052278004314
      sGroup: 5
    - lines_out:
      - L611
      sources_out: []
      min_fault_a: 484.33047337938274
      sGroup: 5
    - lines_out:
      - L611
      sources_out:
      - S3
      min_fault_a: 483.81842693044655
      sGroup: 5
    - lines_out:
      - L1011
      sources_out: []
      min_fault_a: 483.56006507318875
      sGroup: 5
    - lines_out: []
      sources_out:
      - S3
      min_fault_a: 482.2943822178899
      sGroup: 5
    - lines_out:
      - L49
      sources_out:
      - S1
      min_fault_a: 481.94526003080307
      sGroup: 5
    - lines_out:
      - L49
      sources_out:
      - S2
      min_fault_a: 481.7875877278537
      sGroup: 5
    - lines_out:
      - L611
      sources_out:
      - S2
      min_fault_a: 481.68018614987744
      sGroup: 5
    - lines_out:
      - L24
      sources_out:
      - S1
      min_fault_a: 481.6103475724366
      sGroup: 5
    - lines_out:
      - L25
      sources_out: []
      min_fault_a: 481.0085828291021
      sGroup: 5
    - lines_out:
      - L34
      sources_out:
      - S1
      min_fault_a: 480.77101661034067
      sGroup: 5
    - lines_out: []
      sources_out:
      - S1
      min_fault_a: 480.14171853767556
      sGroup: 5
    - lines_out:
      - L47
      sources_out:
      - S1
      min_fault_a: 480.1384962681627
      sGroup: 5
    - lines_out:
      - L45
      sources_out:
      - S1
      min_fault_a: 479.6250535129794
      sGroup: 5
    - lines_out:
      - L1011
      sources_out:
      - S8
      min_fault_a: 479.57547893426056
      sGroup: 5
    - lines_out:
      - L34
      sources_out:
      - S2
      min_fault_a: 479.1696217784617
      sGroup: 5
    - lines_out:
      - L12
      sources_out:
      - S1
      min_fault_a: 479.1601064165325
      sGroup: 5
    - lines_out:
      - L15
      sources_out:
      - S1
      min_fault_a: 479.15908749991473
      sGroup: 5
    - lines_out:
      - L910
      sources_out:
      - S8
      min_fault_a: 478.87485491939174
      sGroup: 5
    - lines_out:
      - L23
      sources_out:
      - S1
      min_fault_a: 478.46662101114975
      sGroup: 5
    - lines_out:
      - L25
      sources_out:
      - S1
      min_fault_a: 477.4119011290401
      sGroup: 5
    - lines_out:
      - L34
      sources_out:
      - S3
      min_fault_a: 476.7116146919944
      sGroup: 5
    - lines_out:
      - L1011
      sources_out:
      - S3
      min_fault_a: 476.34377933387384
      sGroup: 5
    - lines_out:
      - L56
      sources_out:
      - S1
      min_fault_a: 475.31741256579664
      sGroup: 5
    - lines_out:
      - L1011
      sources_out:
      - S2
      min_fault_a: 474.21847658280745
      sGroup: 5
    - lines_out:
      - L78
      sources_out:
      - S3
      min_fault_a: 472.8227374490834
      sGroup: 5
    - lines_out:
      - L12
      sources_out:
      - S2
      min_fault_a: 472.61829309360496
      sGroup: 5
    - lines_out:
      - L49
      sources_out:
      - S3
      min_fault_a: 472.44593257607704
      sGroup: 5
    - lines_out:
      - L25
      sources_out:
      - S2
      min_fault_a: 470.83660769210576
      sGroup: 5
    - lines_out:
      - L910
      sources_out:
      - S1
      min_fault_a: 469.25280653579557
      sGroup: 5
    - lines_out:
      - L910
      sources_out:
      - S2
      min_fault_a: 467.4328604343989
      sGroup: 5
    - lines_out:
      - L15
      sources_out: []
      min_fault_a: 467.1650698265429
      sGroup: 5
    - lines_out:
      - L56
      sources_out: []
      min_fault_a: 464.9888206847729
      sGroup: 5
    - lines_out:
      - L25
      sources_out:
      - S3
      min_fault_a: 463.07523257962924
      sGroup: 5
    - lines_out:
      - L910
      sources_out:
      - S3
      min_fault_a: 461.5422331397822
      sGroup: 5
    - lines_out:
      - L56
      sources_out:
      - S2
      min_fault_a: 460.87947380502544
      sGroup: 5
    - lines_out:
      - L12
      sources_out:
      - S3
      min_fault_a: 460.1851155249908
      sGroup: 5
    - lines_out:
      - L15
      sources_out:
      - S8
      min_fault_a: 460.0417866531208
      sGroup: 5
    - lines_out:
      - L56
      sources_out:
      - S8
      min_fault_a: 458.14139385588726
      sGroup: 5
    - lines_out:
      - L56
      sources_out:
      - S3
      min_fault_a: 456.237069974123
      sGroup: 5
    - lines_out:
      - L15
      sources_out:
      - S2
      min_fault_a: 455.61698674964777
      sGroup: 5
    - lines_out:
      - L15
      sources_out:
      - S3
      min_fault_a: 451.2058731329846
      sGroup: 5
    - lines_out:
      - L78
      sources_out:
      - S1
      min_fault_a: 443.21297800955085
      sGroup: 5
    - lines_out:
      - L56
      sources_out:
      - S6
      min_fault_a: 431.4518672140645
      sGroup: 5
  R613:
    relay: R613
    width_a: 70.0
    groups:
    - sGroup: 1
      lower_a: 658.0182224946466
      upper_a: 728.0182224946466
      StrVal: 373.1725653527305
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 2
      lower_a: 588.0182224946466
      upper_a: 658.0182224946466
      StrVal: 373.1725653527305
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 3
      lower_a: 518.0182224946466
      upper_a: 588.0182224946466
      StrVal: 373.1725653527305
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 4
      lower_a: 448.0182224946466
      upper_a: 518.0182224946466
      StrVal: 373.1725653527305
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 5
      lower_a: 378.0182224946466
      upper_a: 448.0182224946466
      StrVal: 373.1725653527305
      TmMult: 0.025
      curve: standard inverse/IEC
    selection:
    - lines_out:
      - L914
      sources_out:
      - S6
      min_fault_a: 728.0182224946466
      sGroup: 1
    - lines_out:
      - L1314
      sources_out:
      - S6
      min_fault_a: 694.9353637296134
      sGroup: 1
    - lines_out:
      - L612
      sources_out:
      - S6
      min_fault_a: 635.374532436484
      sGroup: 2
    - lines_out:
      - L1213
      sources_out:
      - S6
      min_fault_a: 628.3914749221694
      sGroup: 2
    - lines_out:
      - L612
      sources_out:
      - S1
      min_fault_a: 621.3494622331499
      sGroup: 2
    - lines_out:
      - L612
      sources_out:
      - S8
      min_fault_a: 612.8023633512399
      sGroup: 2
    - lines_out:
      - L612
      sources_out:
      - S3
      min_fault_a: 607.1407457661298
      sGroup: 2
    - lines_out:
      - L612
      sources_out: []
      min_fault_a: 605.2846793736469
      sGroup: 2
    - lines_out:
      - L612
      sources_out:
      - S2
      min_fault_a: 603.4840446614869
      sGroup: 2
    - lines_out:
      - L914
      sources_out: []
      min_fault_a: 601.2494437322597
      sGroup: 2
    - lines_out:
      - L1213
      sources_out:
      - S1
      min_fault_a: 588.09526300505
      sGroup: 2
    - lines_out:
      - L1213
      sources_out:
      - S8
      min_fault_a: 578.6645958390998
      sGroup: 3
    - lines_out:
      - L914
      sources_out:
      - S2
      min_fault_a: 577.3135545471524
      sGroup: 3
    - lines_out:
      - L1213
      sources_out:
      - S3
      min_fault_a: 573.0263322046561
      sGroup: 3
    - lines_out:
      - L1314
      sources_out: []
      min_fault_a: 572.6434938761972
      sGroup: 3
    - lines_out:
      - L1213
      sources_out: []
      min_fault_a: 571.0379773567556
      sGroup: 3
    - lines_out:
      - L1213
      sources_out:
      - S2
      min_fault_a: 569.3291484001891
      sGroup: 3
    - lines_out:
      - L914
      sources_out:
      - S3
      min_fault_a: 562.1625353569196
      sGroup: 3
    - lines_out:
      - L914
      sources_out:
      - S8
      min_fault_a: 557.5991986640109
      sGroup: 3
    - lines_out:
      - L1314
      sources_out:
      - S2
      min_fault_a: 553.852540928876
      sGroup: 3
    - lines_out:
      - L1314
      sources_out:
      - S3
      min_fault_a: 542.7892380050074
      sGroup: 3
    - lines_out:
      - L79
      sources_out:
      - S6
      min_fault_a: 540.1830297499212
      sGroup: 3
    - lines_out:
      - L1314
      sources_out:
      - S8
      min_fault_a: 536.0829479504182
      sGroup: 3
    - lines_out:
      - L611
      sources_out:
      - S1
      min_fault_a: 526.07187093837
      sGroup: 3
    - lines_out:
      - L611
      sources_out:
      - S8
      min_fault_a: 525.9026808540156
      sGroup: 3
    - lines_out:
      - L611
      sources_out:
      - S3
      min_fault_a: 522.2227514560192
      sGroup: 3
    - lines_out:
      - L47
      sources_out:
      - S6
      min_fault_a: 522.0235543658782
      sGroup: 3
    - lines_out:
      - L611
      sources_out:
      - S2
      min_fault_a: 515.0205484989131
      sGroup: 4
    - lines_out:
      - L611
      sources_out: []
      min_fault_a: 514.4862062090525
      sGroup: 4
    - lines_out:
      - L914
      sources_out:
      - S1
      min_fault_a: 513.3860077639683
      sGroup: 4
    - lines_out:
      - L78
      sources_out:
      - S6
      min_fault_a: 500.1474124394604
      sGroup: 4
    - lines_out:
      - L1011
      sources_out:
      - S8
      min_fault_a: 499.2389300774978
      sGroup: 4
    - lines_out:
      - L1011
      sources_out:
      - S1
      min_fault_a: 498.5303524042942
      sGroup: 4
    - lines_out:
      - L1314
      sources_out:
      - S1
      min_fault_a: 495.81074890709596
      sGroup: 4
    - lines_out:
      - L1011
      sources_out:
      - S3
      min_fault_a: 494.47910844329857
      sGroup: 4
    - lines_out:
      - L79
      sources_out:
      - S1
      min_fault_a: 493.2061240108149
      sGroup: 4
    - lines_out:
      - L45
      sources_out:
      - S6
      min_fault_a: 488.76836340379907
      sGroup: 4
    - lines_out:
      - L1011
      sources_out:
      - S2
      min_fault_a: 488.35677361127244
      sGroup: 4
    - lines_out:
      - L1011
      sources_out: []
      min_fault_a: 486.50898306403104
      sGroup: 4
    - lines_out:
      - L49
      sources_out:
      - S1
      min_fault_a: 485.6247725418797
      sGroup: 4
    - lines_out:
      - L24
      sources_out:
      - S1
      min_fault_a: 484.83122123118255
      sGroup: 4
    - lines_out:
      - L34
      sources_out:
      - S1
      min_fault_a: 483.67719404032516
      sGroup: 4
    - lines_out:
      - L47
      sources_out:
      - S8
      min_fault_a: 481.69331250050783
      sGroup: 4
    - lines_out: []
      sources_out:
      - S1
      min_fault_a: 481.5214940737997
      sGroup: 4
    - lines_out:
      - L47
      sources_out:
      - S1
      min_fault_a: 481.5142639821815
      sGroup: 4
    - lines_out:
      - L45
      sources_out:
      - S1
      min_fault_a: 480.5666537938446
      sGroup: 4
    - lines_out:
      - L79
      sources_out:
      - S8
      min_fault_a: 480.4764331423449
      sGroup: 4
    - lines_out:
      - L12
      sources_out:
      - S1
      min_fault_a: 479.84389640913946
      sGroup: 4
    - lines_out:
      - L15
      sources_out:
      - S1
      min_fault_a: 479.84308918524755
      sGroup: 4
    - lines_out:
      - L79
      sources_out:
      - S3
      min_fault_a: 479.81476151715026
      sGroup: 4
    - lines_out:
      - L79
      sources_out: []
      min_fault_a: 479.8146084575049
      sGroup: 4
    - lines_out:
      - L49
      sources_out:
      - S8
      min_fault_a: 479.6808983324184
      sGroup: 4
    - lines_out:
      - L23
      sources_out:
      - S1
      min_fault_a: 478.70297912239187
      sGroup: 4
    - lines_out:
      - L34
      sources_out:
      - S8
      min_fault_a: 478.3953878339885
      sGroup: 4
    - lines_out:
      - L24
      sources_out:
      - S8
      min_fault_a: 478.074596353734
      sGroup: 4
    - lines_out:
      - L24
      sources_out:
      - S6
      min_fault_a: 478.07091028147113
      sGroup: 4
    - lines_out:
      - L45
      sources_out:
      - S8
      min_fault_a: 477.7256827006204
      sGroup: 4
    - lines_out:
      - L56
      sources_out:
      - S1
      min_fault_a: 477.39127708747685
      sGroup: 4
    - lines_out:
      - L79
      sources_out:
      - S2
      min_fault_a: 477.3910911497066
      sGroup: 4
    - lines_out:
      - L78
      sources_out:
      - S3
      min_fault_a: 477.0938803447515
      sGroup: 4
    - lines_out:
      - L25
      sources_out:
      - S1
      min_fault_a: 476.84878853451926
      sGroup: 4
    - lines_out:
      - L45
      sources_out:
      - S3
      min_fault_a: 476.07522051226186
      sGroup: 4
    - lines_out:
      - L49
      sources_out:
      - S6
      min_fault_a: 475.88020969754996
      sGroup: 4
    - lines_out: []
      sources_out:
      - S8
      min_fault_a: 475.27247372218466
      sGroup: 4
    - lines_out:
      - L78
      sources_out: []
      min_fault_a: 475.2724712774278
      sGroup: 4
    - lines_out:
      - L78
      sources_out:
      - S8
      min_fault_a: 475.27247127742436
      sGroup: 4
    - lines_out:
      - L12
      sources_out:
      - S8
      min_fault_a: 475.25499483157785
      sGroup: 4
    - lines_out:
      - L24
      sources_out:
      - S3
      min_fault_a: 474.32690674435787
      sGroup: 4
    - lines_out:
      - L34
      sources_out:
      - S6
      min_fault_a: 474.270255909112
      sGroup: 4
    - lines_out:
      - L23
      sources_out:
      - S8
      min_fault_a: 473.8850867352557
      sGroup: 4
    - lines_out:
      - L23
      sources_out:
      - S3
      min_fault_a: 473.77377405330697
      sGroup: 4
    - lines_out:
      - L78
      sources_out:
      - S2
      min_fault_a: 473.5724020647453
      sGroup: 4
    - lines_out:
      - L49
      sources_out:
      - S3
      min_fault_a: 473.0977951645864
      sGroup: 4
    - lines_out:
      - L34
      sources_out: []
      min_fault_a: 472.77182743501703
      sGroup: 4
    - lines_out:
      - L49
      sources_out: []
      min_fault_a: 472.624065930306
      sGroup: 4
    - lines_out:
      - L34
      sources_out:
      - S2
      min_fault_a: 471.87231234117553
      sGroup: 4
    - lines_out:
      - L49
      sources_out:
      - S2
      min_fault_a: 471.57800284444073
      sGroup: 4
    - lines_out:
      - L24
      sources_out: []
      min_fault_a: 471.4151837572626
      sGroup: 4
    - lines_out: []
      sources_out:
      - S3
      min_fault_a: 470.85466849717227
      sGroup: 4
    - lines_out:
      - L12
      sources_out: []
      min_fault_a: 470.64317695001563
      sGroup: 4
    - lines_out:
      - L56
      sources_out: []
      min_fault_a: 470.6363196035174
      sGroup: 4
    - lines_out:
      - L34
      sources_out:
      - S3
      min_fault_a: 470.39943767365986
      sGroup: 4
    - lines_out:
      - L25
      sources_out:
      - S8
      min_fault_a: 470.38892666927796
      sGroup: 4
    - lines_out:
      - L12
      sources_out:
      - S3
      min_fault_a: 470.33964615777546
      sGroup: 4
    - lines_out:
      - L24
      sources_out:
      - S2
      min_fault_a: 469.66453362363507
      sGroup: 4
    - lines_out:
      - L45
      sources_out:
      - S2
      min_fault_a: 469.4046141737358
      sGroup: 4
    - lines_out: []
      sources_out: []
      min_fault_a: 469.14599800530794
      sGroup: 4
    - lines_out:
      - L47
      sources_out: []
      min_fault_a: 468.6294531045377
      sGroup: 4
    - lines_out: []
      sources_out:
      - S2
      min_fault_a: 468.6056919555687
      sGroup: 4
    - lines_out:
      - L25
      sources_out:
      - S3
      min_fault_a: 468.46660179494313
      sGroup: 4
    - lines_out:
      - L47
      sources_out:
      - S3
      min_fault_a: 468.4654649768485
      sGroup: 4
    - lines_out: []
      sources_out:
      - S6
      min_fault_a: 468.28606041336525
      sGroup: 4
    - lines_out:
      - L15
      sources_out: []
      min_fault_a: 467.98246356495304
      sGroup: 4
    - lines_out:
      - L45
      sources_out: []
      min_fault_a: 467.5191831821873
      sGroup: 4
    - lines_out:
      - L25
      sources_out:
      - S2
      min_fault_a: 467.38378804753035
      sGroup: 4
    - lines_out:
      - L47
      sources_out:
      - S2
      min_fault_a: 467.3059487084887
      sGroup: 4
    - lines_out:
      - L23
      sources_out: []
      min_fault_a: 467.230982745593
      sGroup: 4
    - lines_out:
      - L15
      sources_out:
      - S8
      min_fault_a: 467.0894545288792
      sGroup: 4
    - lines_out:
      - L12
      sources_out:
      - S2
      min_fault_a: 466.9879309964548
      sGroup: 4
    - lines_out:
      - L56
      sources_out:
      - S2
      min_fault_a: 466.5568164402628
      sGroup: 4
    - lines_out:
      - L23
      sources_out:
      - S2
      min_fault_a: 466.20302943166837
      sGroup: 4
    - lines_out:
      - L56
      sources_out:
      - S8
      min_fault_a: 465.4962627420544
      sGroup: 4
    - lines_out:
      - L25
      sources_out: []
      min_fault_a: 464.47810862868346
      sGroup: 4
    - lines_out:
      - L23
      sources_out:
      - S6
      min_fault_a: 464.1741585655662
      sGroup: 4
    - lines_out:
      - L56
      sources_out:
      - S3
      min_fault_a: 464.1423786621617
      sGroup: 4
    - lines_out:
      - L910
      sources_out:
      - S8
      min_fault_a: 462.1385603290306
      sGroup: 4
    - lines_out:
      - L910
      sources_out:
      - S1
      min_fault_a: 460.653625391266
      sGroup: 4
    - lines_out:
      - L15
      sources_out:
      - S2
      min_fault_a: 458.8645762233849
      sGroup: 4
    - lines_out:
      - L910
      sources_out:
      - S3
      min_fault_a: 457.5953331300996
      sGroup: 4
    - lines_out:
      - L25
      sources_out:
      - S6
      min_fault_a: 457.4819321592632
      sGroup: 4
    - lines_out:
      - L15
      sources_out:
      - S3
      min_fault_a: 457.3845638748882
      sGroup: 4
    - lines_out:
      - L78
      sources_out:
      - S1
      min_fault_a: 453.1105272380497
      sGroup: 4
    - lines_out:
      - L910
      sources_out:
      - S2
      min_fault_a: 451.2495729206321
      sGroup: 4
    - lines_out:
      - L910
      sources_out: []
      min_fault_a: 449.0774546061444
      sGroup: 4
    - lines_out:
      - L12
      sources_out:
      - S6
      min_fault_a: 448.2080960238082
      sGroup: 4
    - lines_out:
      - L611
      sources_out:
      - S6
      min_fault_a: 418.001739305581
      sGroup: 5
    - lines_out:
      - L1011
      sources_out:
      - S6
      min_fault_a: 412.86678446480505
      sGroup: 5
    - lines_out:
      - L910
      sources_out:
      - S6
      min_fault_a: 410.06011311079436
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
      lower_a: 483.6444665297091
      upper_a: 533.6444665297091
      StrVal: 303.4010438286651
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 2
      lower_a: 383.6444665297091
      upper_a: 433.6444665297091
      StrVal: 303.4010438286651
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 3
      lower_a: 333.6444665297091
      upper_a: 383.6444665297091
      StrVal: 303.4010438286651
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 4
      lower_a: 283.6444665297091
      upper_a: 333.6444665297091
      StrVal: 283.6444665297091
      TmMult: 0.025
      curve: standard inverse/IEC
    selection:
    - lines_out:
      - L79
      sources_out:
      - S1
      min_fault_a: 533.6444665297091
      sGroup: 1
    - lines_out:
      - L79
      sources_out: []
      min_fault_a: 526.4512644015806
      sGroup: 1
    - lines_out:
      - L79
      sources_out:
      - S2
      min_fault_a: 522.5868592396702
      sGroup: 1
    - lines_out:
      - L79
      sources_out:
      - S3
      min_fault_a: 520.3700033161977
      sGroup: 1
    - lines_out:
      - L79
      sources_out:
      - S6
      min_fault_a: 519.5575186463536
      sGroup: 1
    - lines_out:
      - L45
      sources_out:
      - S3
      min_fault_a: 426.2127995990261
      sGroup: 2
    - lines_out:
      - L49
      sources_out:
      - S3
      min_fault_a: 426.06246235885914
      sGroup: 2
    - lines_out:
      - L24
      sources_out:
      - S3
      min_fault_a: 424.8886031816014
      sGroup: 2
    - lines_out:
      - L23
      sources_out:
      - S3
      min_fault_a: 423.68983171503055
      sGroup: 2
    - lines_out:
      - L12
      sources_out:
      - S3
      min_fault_a: 421.3516339360719
      sGroup: 2
    - lines_out: []
      sources_out:
      - S3
      min_fault_a: 417.76927660403015
      sGroup: 2
    - lines_out:
      - L910
      sources_out:
      - S3
      min_fault_a: 417.4499398712172
      sGroup: 2
    - lines_out:
      - L1213
      sources_out:
      - S3
      min_fault_a: 416.87405552722
      sGroup: 2
    - lines_out:
      - L34
      sources_out:
      - S3
      min_fault_a: 416.8612120988626
      sGroup: 2
    - lines_out:
      - L34
      sources_out:
      - S1
      min_fault_a: 416.4860092083843
      sGroup: 2
    - lines_out:
      - L34
      sources_out:
      - S2
      min_fault_a: 415.7090652504274
      sGroup: 2
    - lines_out:
      - L56
      sources_out:
      - S3
      min_fault_a: 415.1934738694497
      sGroup: 2
    - lines_out:
      - L25
      sources_out:
      - S3
      min_fault_a: 414.5890376180043
      sGroup: 2
    - lines_out:
      - L24
      sources_out:
      - S1
      min_fault_a: 414.5305181957065
      sGroup: 2
    - lines_out:
      - L56
      sources_out:
      - S2
      min_fault_a: 413.97364771390096
      sGroup: 2
    - lines_out:
      - L612
      sources_out:
      - S3
      min_fault_a: 413.937393210522
      sGroup: 2
    - lines_out:
      - L914
      sources_out:
      - S3
      min_fault_a: 413.75919427331104
      sGroup: 2
    - lines_out:
      - L56
      sources_out: []
      min_fault_a: 413.6486167951078
      sGroup: 2
    - lines_out:
      - L34
      sources_out: []
      min_fault_a: 412.9341422940499
      sGroup: 2
    - lines_out:
      - L12
      sources_out:
      - S2
      min_fault_a: 412.3999576951126
      sGroup: 2
    - lines_out:
      - L910
      sources_out:
      - S1
      min_fault_a: 412.21885857305745
      sGroup: 2
    - lines_out:
      - L56
      sources_out:
      - S1
      min_fault_a: 412.1438214845009
      sGroup: 2
    - lines_out:
      - L49
      sources_out:
      - S2
      min_fault_a: 412.1416086598765
      sGroup: 2
    - lines_out:
      - L910
      sources_out:
      - S2
      min_fault_a: 411.5189073928183
      sGroup: 2
    - lines_out:
      - L24
      sources_out:
      - S2
      min_fault_a: 411.07465533975034
      sGroup: 2
    - lines_out:
      - L45
      sources_out:
      - S2
      min_fault_a: 410.2240660755648
      sGroup: 2
    - lines_out:
      - L24
      sources_out: []
      min_fault_a: 410.02032958797037
      sGroup: 2
    - lines_out:
      - L613
      sources_out:
      - S3
      min_fault_a: 409.7727911195876
      sGroup: 2
    - lines_out: []
      sources_out:
      - S1
      min_fault_a: 409.085190768927
      sGroup: 2
    - lines_out:
      - L914
      sources_out:
      - S1
      min_fault_a: 409.0614806237668
      sGroup: 2
    - lines_out: []
      sources_out:
      - S2
      min_fault_a: 408.900300890402
      sGroup: 2
    - lines_out:
      - L1213
      sources_out:
      - S1
      min_fault_a: 408.43356883311776
      sGroup: 2
    - lines_out:
      - L914
      sources_out:
      - S2
      min_fault_a: 408.185541583061
      sGroup: 2
    - lines_out:
      - L1213
      sources_out:
      - S2
      min_fault_a: 408.1498654679437
      sGroup: 2
    - lines_out:
      - L910
      sources_out: []
      min_fault_a: 408.09605272198024
      sGroup: 2
    - lines_out:
      - L45
      sources_out:
      - S1
      min_fault_a: 407.7260323148017
      sGroup: 2
    - lines_out:
      - L15
      sources_out:
      - S3
      min_fault_a: 407.55940658093465
      sGroup: 2
    - lines_out:
      - L25
      sources_out:
      - S2
      min_fault_a: 407.28121220134494
      sGroup: 2
    - lines_out:
      - L1011
      sources_out:
      - S3
      min_fault_a: 406.87896366091326
      sGroup: 2
    - lines_out:
      - L15
      sources_out:
      - S1
      min_fault_a: 406.8544007866433
      sGroup: 2
    - lines_out:
      - L12
      sources_out:
      - S1
      min_fault_a: 406.8543470941381
      sGroup: 2
    - lines_out:
      - L49
      sources_out:
      - S1
      min_fault_a: 406.4896164561984
      sGroup: 2
    - lines_out:
      - L612
      sources_out:
      - S1
      min_fault_a: 405.41883392497425
      sGroup: 2
    - lines_out:
      - L23
      sources_out:
      - S1
      min_fault_a: 405.3995862829038
      sGroup: 2
    - lines_out: []
      sources_out: []
      min_fault_a: 405.38072949630856
      sGroup: 2
    - lines_out:
      - L612
      sources_out:
      - S2
      min_fault_a: 405.18479704463044
      sGroup: 2
    - lines_out:
      - L914
      sources_out: []
      min_fault_a: 404.9735990672977
      sGroup: 2
    - lines_out:
      - L1213
      sources_out: []
      min_fault_a: 404.71988110903874
      sGroup: 2
    - lines_out:
      - L1314
      sources_out:
      - S3
      min_fault_a: 404.55303499652956
      sGroup: 2
    - lines_out:
      - L15
      sources_out: []
      min_fault_a: 404.50601292857647
      sGroup: 2
    - lines_out:
      - L23
      sources_out:
      - S2
      min_fault_a: 404.1437724613734
      sGroup: 2
    - lines_out:
      - L49
      sources_out: []
      min_fault_a: 403.26999800065977
      sGroup: 2
    - lines_out:
      - L25
      sources_out:
      - S1
      min_fault_a: 402.86404455412
      sGroup: 2
    - lines_out:
      - L12
      sources_out: []
      min_fault_a: 402.81618775389575
      sGroup: 2
    - lines_out:
      - L45
      sources_out: []
      min_fault_a: 402.8134715700649
      sGroup: 2
    - lines_out:
      - L15
      sources_out:
      - S2
      min_fault_a: 402.4740602803502
      sGroup: 2
    - lines_out:
      - L613
      sources_out:
      - S1
      min_fault_a: 401.72532891498724
      sGroup: 2
    - lines_out:
      - L612
      sources_out: []
      min_fault_a: 401.7226044909913
      sGroup: 2
    - lines_out:
      - L23
      sources_out: []
      min_fault_a: 401.5857134552586
      sGroup: 2
    - lines_out:
      - L613
      sources_out:
      - S2
      min_fault_a: 401.33607776531426
      sGroup: 2
    - lines_out:
      - L1011
      sources_out:
      - S1
      min_fault_a: 401.0896935448211
      sGroup: 2
    - lines_out:
      - L1011
      sources_out:
      - S2
      min_fault_a: 399.7407700280197
      sGroup: 2
    - lines_out:
      - L1314
      sources_out:
      - S1
      min_fault_a: 399.37420189058196
      sGroup: 2
    - lines_out:
      - L25
      sources_out: []
      min_fault_a: 399.1542865762583
      sGroup: 2
    - lines_out:
      - L613
      sources_out: []
      min_fault_a: 398.0586983203474
      sGroup: 2
    - lines_out:
      - L1314
      sources_out:
      - S2
      min_fault_a: 397.7831788827349
      sGroup: 2
    - lines_out:
      - L1011
      sources_out: []
      min_fault_a: 397.289462632534
      sGroup: 2
    - lines_out:
      - L1314
      sources_out: []
      min_fault_a: 395.5554522398586
      sGroup: 2
    - lines_out:
      - L611
      sources_out:
      - S3
      min_fault_a: 391.08822578580356
      sGroup: 2
    - lines_out:
      - L79
      sources_out:
      - S8
      min_fault_a: 385.8576693206295
      sGroup: 2
    - lines_out:
      - L611
      sources_out:
      - S1
      min_fault_a: 384.73470048926737
      sGroup: 2
    - lines_out:
      - L611
      sources_out:
      - S2
      min_fault_a: 383.7891659136447
      sGroup: 2
    - lines_out:
      - L611
      sources_out: []
      min_fault_a: 381.15890371008084
      sGroup: 3
    - lines_out:
      - L49
      sources_out:
      - S8
      min_fault_a: 372.53352703844644
      sGroup: 3
    - lines_out:
      - L910
      sources_out:
      - S6
      min_fault_a: 336.2519956234564
      sGroup: 3
    - lines_out:
      - L914
      sources_out:
      - S6
      min_fault_a: 336.10024035208556
      sGroup: 3
    - lines_out:
      - L24
      sources_out:
      - S6
      min_fault_a: 329.8383727774903
      sGroup: 4
    - lines_out:
      - L34
      sources_out:
      - S6
      min_fault_a: 328.8247726592028
      sGroup: 4
    - lines_out:
      - L1314
      sources_out:
      - S6
      min_fault_a: 325.8672860486484
      sGroup: 4
    - lines_out:
      - L78
      sources_out:
      - S3
      min_fault_a: 325.6956265936934
      sGroup: 4
    - lines_out:
      - L1011
      sources_out:
      - S6
      min_fault_a: 324.66393959989557
      sGroup: 4
    - lines_out:
      - L12
      sources_out:
      - S6
      min_fault_a: 322.5522285381827
      sGroup: 4
    - lines_out:
      - L45
      sources_out:
      - S6
      min_fault_a: 322.5008851228859
      sGroup: 4
    - lines_out:
      - L34
      sources_out:
      - S8
      min_fault_a: 322.06785501441277
      sGroup: 4
    - lines_out:
      - L24
      sources_out:
      - S8
      min_fault_a: 321.30018831054434
      sGroup: 4
    - lines_out:
      - L1213
      sources_out:
      - S6
      min_fault_a: 319.43133281099904
      sGroup: 4
    - lines_out: []
      sources_out:
      - S6
      min_fault_a: 318.94537890577135
      sGroup: 4
    - lines_out:
      - L45
      sources_out:
      - S8
      min_fault_a: 317.4910141995014
      sGroup: 4
    - lines_out:
      - L78
      sources_out:
      - S2
      min_fault_a: 317.4053553059377
      sGroup: 4
    - lines_out:
      - L23
      sources_out:
      - S6
      min_fault_a: 317.1942590569977
      sGroup: 4
    - lines_out:
      - L612
      sources_out:
      - S6
      min_fault_a: 316.5334915798181
      sGroup: 4
    - lines_out:
      - L613
      sources_out:
      - S6
      min_fault_a: 315.64176812896727
      sGroup: 4
    - lines_out:
      - L910
      sources_out:
      - S8
      min_fault_a: 314.02959843421996
      sGroup: 4
    - lines_out:
      - L12
      sources_out:
      - S8
      min_fault_a: 313.7432251113495
      sGroup: 4
    - lines_out:
      - L78
      sources_out:
      - S8
      min_fault_a: 313.60767844378853
      sGroup: 4
    - lines_out:
      - L78
      sources_out: []
      min_fault_a: 313.6076784437869
      sGroup: 4
    - lines_out: []
      sources_out:
      - S8
      min_fault_a: 313.60764569284316
      sGroup: 4
    - lines_out:
      - L1213
      sources_out:
      - S8
      min_fault_a: 312.6851735113138
      sGroup: 4
    - lines_out:
      - L23
      sources_out:
      - S8
      min_fault_a: 311.0057341364531
      sGroup: 4
    - lines_out:
      - L914
      sources_out:
      - S8
      min_fault_a: 310.29428724107703
      sGroup: 4
    - lines_out:
      - L612
      sources_out:
      - S8
      min_fault_a: 309.69770036833523
      sGroup: 4
    - lines_out:
      - L611
      sources_out:
      - S6
      min_fault_a: 308.97540200773045
      sGroup: 4
    - lines_out:
      - L25
      sources_out:
      - S6
      min_fault_a: 308.6671545934567
      sGroup: 4
    - lines_out:
      - L56
      sources_out:
      - S8
      min_fault_a: 308.6221998468082
      sGroup: 4
    - lines_out:
      - L15
      sources_out:
      - S8
      min_fault_a: 307.5722391708733
      sGroup: 4
    - lines_out:
      - L25
      sources_out:
      - S8
      min_fault_a: 307.055689307816
      sGroup: 4
    - lines_out:
      - L78
      sources_out:
      - S1
      min_fault_a: 305.6448948043937
      sGroup: 4
    - lines_out:
      - L613
      sources_out:
      - S8
      min_fault_a: 305.4321046752482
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
      lower_a: 644.0374210184359
      upper_a: 714.0374210184359
      StrVal: 557.2475870473379
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 2
      lower_a: 574.0374210184359
      upper_a: 644.0374210184359
      StrVal: 557.2475870473379
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 3
      lower_a: 504.0374210184359
      upper_a: 574.0374210184359
      StrVal: 504.0374210184359
      TmMult: 0.025
      curve: standard inverse/IEC
    selection:
    - lines_out:
      - L49
      sources_out:
      - S6
      min_fault_a: 714.0374210184359
      sGroup: 1
    - lines_out:
      - L49
      sources_out:
      - S8
      min_fault_a: 705.1457131729456
      sGroup: 1
    - lines_out:
      - L56
      sources_out:
      - S6
      min_fault_a: 655.3712206623163
      sGroup: 1
    - lines_out:
      - L49
      sources_out: []
      min_fault_a: 614.6795101844762
      sGroup: 2
    - lines_out:
      - L49
      sources_out:
      - S2
      min_fault_a: 592.4263600344788
      sGroup: 2
    - lines_out:
      - L49
      sources_out:
      - S1
      min_fault_a: 590.1945989799025
      sGroup: 2
    - lines_out:
      - L25
      sources_out:
      - S6
      min_fault_a: 588.5667476618604
      sGroup: 2
    - lines_out:
      - L611
      sources_out:
      - S6
      min_fault_a: 587.8154739006391
      sGroup: 2
    - lines_out:
      - L613
      sources_out:
      - S6
      min_fault_a: 581.7040327459575
      sGroup: 2
    - lines_out:
      - L23
      sources_out:
      - S6
      min_fault_a: 581.0737875466498
      sGroup: 2
    - lines_out:
      - L612
      sources_out:
      - S6
      min_fault_a: 580.8291481326487
      sGroup: 2
    - lines_out: []
      sources_out:
      - S6
      min_fault_a: 578.6376845446433
      sGroup: 2
    - lines_out:
      - L15
      sources_out:
      - S6
      min_fault_a: 578.5751990668922
      sGroup: 2
    - lines_out:
      - L1213
      sources_out:
      - S6
      min_fault_a: 578.191870436195
      sGroup: 2
    - lines_out:
      - L1011
      sources_out:
      - S6
      min_fault_a: 573.2891571576337
      sGroup: 3
    - lines_out:
      - L1314
      sources_out:
      - S6
      min_fault_a: 572.1521554998942
      sGroup: 3
    - lines_out:
      - L45
      sources_out:
      - S6
      min_fault_a: 571.5780548450755
      sGroup: 3
    - lines_out:
      - L12
      sources_out:
      - S6
      min_fault_a: 567.7945322717533
      sGroup: 3
    - lines_out:
      - L34
      sources_out:
      - S6
      min_fault_a: 561.4122028151013
      sGroup: 3
    - lines_out:
      - L24
      sources_out:
      - S6
      min_fault_a: 560.1845563223653
      sGroup: 3
    - lines_out:
      - L914
      sources_out:
      - S6
      min_fault_a: 558.2531675132026
      sGroup: 3
    - lines_out:
      - L910
      sources_out:
      - S6
      min_fault_a: 557.9750848810121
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
      lower_a: 994.0157264551133
      upper_a: 1104.0157264551133
      StrVal: 497.00786322755664
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 2
      lower_a: 884.0157264551133
      upper_a: 994.0157264551133
      StrVal: 442.00786322755664
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 3
      lower_a: 774.0157264551133
      upper_a: 884.0157264551133
      StrVal: 387.00786322755664
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 4
      lower_a: 664.0157264551133
      upper_a: 774.0157264551133
      StrVal: 368.2129977637235
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 5
      lower_a: 554.0157264551133
      upper_a: 664.0157264551133
      StrVal: 368.2129977637235
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 6
      lower_a: 444.0157264551133
      upper_a: 554.0157264551133
      StrVal: 368.2129977637235
      TmMult: 0.025
      curve: standard inverse/IEC
    selection:
    - lines_out:
      - L611
      sources_out:
      - S8
      min_fault_a: 1104.0157264551133
      sGroup: 1
    - lines_out:
      - L1011
      sources_out:
      - S8
      min_fault_a: 1055.957743477863
      sGroup: 1
    - lines_out:
      - L611
      sources_out: []
      min_fault_a: 1029.126642651985
      sGroup: 1
    - lines_out:
      - L611
      sources_out:
      - S1
      min_fault_a: 992.4672387616317
      sGroup: 2
    - lines_out:
      - L611
      sources_out:
      - S2
      min_fault_a: 991.036874975748
      sGroup: 2
    - lines_out:
      - L1011
      sources_out: []
      min_fault_a: 976.5482128431812
      sGroup: 2
    - lines_out:
      - L611
      sources_out:
      - S3
      min_fault_a: 952.3387643567478
      sGroup: 2
    - lines_out:
      - L611
      sources_out:
      - S6
      min_fault_a: 951.8885218968398
      sGroup: 2
    - lines_out:
      - L1011
      sources_out:
      - S2
      min_fault_a: 936.9935032988801
      sGroup: 2
    - lines_out:
      - L1011
      sources_out:
      - S1
      min_fault_a: 934.8848859943671
      sGroup: 2
    - lines_out:
      - L1011
      sources_out:
      - S6
      min_fault_a: 906.5658760422476
      sGroup: 2
    - lines_out:
      - L1011
      sources_out:
      - S3
      min_fault_a: 898.4857902253929
      sGroup: 2
    - lines_out:
      - L78
      sources_out:
      - S6
      min_fault_a: 789.5514728714325
      sGroup: 3
    - lines_out:
      - L56
      sources_out:
      - S8
      min_fault_a: 782.1441362650835
      sGroup: 3
    - lines_out:
      - L56
      sources_out:
      - S6
      min_fault_a: 777.5089915779903
      sGroup: 3
    - lines_out:
      - L25
      sources_out:
      - S6
      min_fault_a: 741.6953788097618
      sGroup: 4
    - lines_out:
      - L47
      sources_out:
      - S6
      min_fault_a: 731.8886186743341
      sGroup: 4
    - lines_out:
      - L25
      sources_out:
      - S8
      min_fault_a: 722.3127986897001
      sGroup: 4
    - lines_out:
      - L79
      sources_out:
      - S6
      min_fault_a: 722.2685006418751
      sGroup: 4
    - lines_out: []
      sources_out:
      - S6
      min_fault_a: 719.791502735517
      sGroup: 4
    - lines_out:
      - L23
      sources_out:
      - S6
      min_fault_a: 717.8821769753049
      sGroup: 4
    - lines_out:
      - L1213
      sources_out:
      - S6
      min_fault_a: 717.6047043029823
      sGroup: 4
    - lines_out:
      - L612
      sources_out:
      - S6
      min_fault_a: 717.5313532052697
      sGroup: 4
    - lines_out:
      - L613
      sources_out:
      - S6
      min_fault_a: 714.9395569450791
      sGroup: 4
    - lines_out:
      - L56
      sources_out: []
      min_fault_a: 710.1312321933209
      sGroup: 4
    - lines_out:
      - L613
      sources_out:
      - S8
      min_fault_a: 699.5386974486578
      sGroup: 4
    - lines_out:
      - L1314
      sources_out:
      - S6
      min_fault_a: 696.5442383829035
      sGroup: 4
    - lines_out: []
      sources_out:
      - S8
      min_fault_a: 695.7458517808864
      sGroup: 4
    - lines_out:
      - L78
      sources_out: []
      min_fault_a: 695.7458387149982
      sGroup: 4
    - lines_out:
      - L78
      sources_out:
      - S8
      min_fault_a: 695.7458387149967
      sGroup: 4
    - lines_out:
      - L914
      sources_out:
      - S6
      min_fault_a: 695.6149421488058
      sGroup: 4
    - lines_out:
      - L23
      sources_out:
      - S8
      min_fault_a: 694.9030060305231
      sGroup: 4
    - lines_out:
      - L612
      sources_out:
      - S8
      min_fault_a: 694.2610177071201
      sGroup: 4
    - lines_out:
      - L1213
      sources_out:
      - S8
      min_fault_a: 693.9076164587744
      sGroup: 4
    - lines_out:
      - L45
      sources_out:
      - S6
      min_fault_a: 675.8920562443616
      sGroup: 4
    - lines_out:
      - L1314
      sources_out:
      - S8
      min_fault_a: 675.2300786902246
      sGroup: 4
    - lines_out:
      - L47
      sources_out: []
      min_fault_a: 674.7617603144096
      sGroup: 4
    - lines_out:
      - L914
      sources_out:
      - S8
      min_fault_a: 674.409156224083
      sGroup: 4
    - lines_out:
      - L56
      sources_out:
      - S2
      min_fault_a: 674.3504928445527
      sGroup: 4
    - lines_out:
      - L78
      sources_out:
      - S2
      min_fault_a: 667.8762960700584
      sGroup: 4
    - lines_out:
      - L25
      sources_out:
      - S1
      min_fault_a: 666.4849198704802
      sGroup: 4
    - lines_out:
      - L23
      sources_out:
      - S1
      min_fault_a: 666.0955937787844
      sGroup: 4
    - lines_out:
      - L25
      sources_out: []
      min_fault_a: 665.8136170281628
      sGroup: 4
    - lines_out:
      - L12
      sources_out:
      - S1
      min_fault_a: 664.7152810120521
      sGroup: 4
    - lines_out:
      - L15
      sources_out:
      - S1
      min_fault_a: 664.7085295743865
      sGroup: 4
    - lines_out: []
      sources_out:
      - S1
      min_fault_a: 663.4543797575416
      sGroup: 5
    - lines_out:
      - L56
      sources_out:
      - S1
      min_fault_a: 663.3293526342819
      sGroup: 5
    - lines_out:
      - L12
      sources_out:
      - S6
      min_fault_a: 661.513666413132
      sGroup: 5
    - lines_out:
      - L47
      sources_out:
      - S1
      min_fault_a: 661.496853350904
      sGroup: 5
    - lines_out:
      - L34
      sources_out:
      - S6
      min_fault_a: 659.5439103601543
      sGroup: 5
    - lines_out:
      - L12
      sources_out:
      - S8
      min_fault_a: 658.7965041404603
      sGroup: 5
    - lines_out:
      - L1213
      sources_out:
      - S1
      min_fault_a: 656.9990272621915
      sGroup: 5
    - lines_out:
      - L612
      sources_out:
      - S1
      min_fault_a: 656.5723469502262
      sGroup: 5
    - lines_out:
      - L45
      sources_out:
      - S1
      min_fault_a: 655.603606282059
      sGroup: 5
    - lines_out:
      - L12
      sources_out: []
      min_fault_a: 654.0798450498936
      sGroup: 5
    - lines_out:
      - L47
      sources_out:
      - S2
      min_fault_a: 653.5889090490294
      sGroup: 5
    - lines_out:
      - L613
      sources_out:
      - S1
      min_fault_a: 652.5767532652276
      sGroup: 5
    - lines_out:
      - L49
      sources_out:
      - S6
      min_fault_a: 652.2027927693562
      sGroup: 5
    - lines_out:
      - L23
      sources_out: []
      min_fault_a: 652.0467321386191
      sGroup: 5
    - lines_out:
      - L45
      sources_out:
      - S8
      min_fault_a: 651.9414969372929
      sGroup: 5
    - lines_out:
      - L24
      sources_out:
      - S6
      min_fault_a: 650.3146428872869
      sGroup: 5
    - lines_out: []
      sources_out: []
      min_fault_a: 646.4861008363964
      sGroup: 5
    - lines_out:
      - L15
      sources_out:
      - S6
      min_fault_a: 644.1035892076998
      sGroup: 5
    - lines_out:
      - L15
      sources_out: []
      min_fault_a: 643.3509874423773
      sGroup: 5
    - lines_out:
      - L1213
      sources_out: []
      min_fault_a: 640.8739640293231
      sGroup: 5
    - lines_out:
      - L23
      sources_out:
      - S2
      min_fault_a: 640.2419881508218
      sGroup: 5
    - lines_out:
      - L612
      sources_out: []
      min_fault_a: 639.6834664129032
      sGroup: 5
    - lines_out:
      - L613
      sources_out: []
      min_fault_a: 639.3622702740803
      sGroup: 5
    - lines_out:
      - L45
      sources_out: []
      min_fault_a: 638.9210556693517
      sGroup: 5
    - lines_out:
      - L24
      sources_out:
      - S1
      min_fault_a: 638.2868778947775
      sGroup: 5
    - lines_out:
      - L47
      sources_out:
      - S3
      min_fault_a: 635.6945164045391
      sGroup: 5
    - lines_out:
      - L34
      sources_out:
      - S1
      min_fault_a: 631.4601518624098
      sGroup: 5
    - lines_out:
      - L15
      sources_out:
      - S8
      min_fault_a: 631.0457116301636
      sGroup: 5
    - lines_out:
      - L34
      sources_out:
      - S8
      min_fault_a: 630.4814535422474
      sGroup: 5
    - lines_out:
      - L24
      sources_out:
      - S8
      min_fault_a: 630.1592232944353
      sGroup: 5
    - lines_out:
      - L25
      sources_out:
      - S2
      min_fault_a: 629.5218428065336
      sGroup: 5
    - lines_out:
      - L49
      sources_out:
      - S8
      min_fault_a: 629.0969535447987
      sGroup: 5
    - lines_out:
      - L79
      sources_out: []
      min_fault_a: 628.9159082515313
      sGroup: 5
    - lines_out:
      - L56
      sources_out:
      - S3
      min_fault_a: 628.4494949141522
      sGroup: 5
    - lines_out: []
      sources_out:
      - S2
      min_fault_a: 628.2965489078341
      sGroup: 5
    - lines_out:
      - L47
      sources_out:
      - S8
      min_fault_a: 622.7109898630084
      sGroup: 5
    - lines_out:
      - L1213
      sources_out:
      - S2
      min_fault_a: 622.5688930622111
      sGroup: 5
    - lines_out:
      - L15
      sources_out:
      - S2
      min_fault_a: 621.0017000675155
      sGroup: 5
    - lines_out:
      - L24
      sources_out: []
      min_fault_a: 620.8115855453939
      sGroup: 5
    - lines_out:
      - L612
      sources_out:
      - S2
      min_fault_a: 620.0677289846728
      sGroup: 5
    - lines_out:
      - L45
      sources_out:
      - S2
      min_fault_a: 617.2783892906043
      sGroup: 5
    - lines_out:
      - L613
      sources_out:
      - S2
      min_fault_a: 616.8373643410536
      sGroup: 5
    - lines_out:
      - L12
      sources_out:
      - S2
      min_fault_a: 616.5940933871643
      sGroup: 5
    - lines_out:
      - L34
      sources_out: []
      min_fault_a: 616.1232259674622
      sGroup: 5
    - lines_out:
      - L25
      sources_out:
      - S3
      min_fault_a: 614.4521972784497
      sGroup: 5
    - lines_out: []
      sources_out:
      - S3
      min_fault_a: 612.6029764013219
      sGroup: 5
    - lines_out:
      - L24
      sources_out:
      - S2
      min_fault_a: 611.0226452481197
      sGroup: 5
    - lines_out:
      - L79
      sources_out:
      - S2
      min_fault_a: 609.687266367994
      sGroup: 5
    - lines_out:
      - L1314
      sources_out: []
      min_fault_a: 607.4511424288376
      sGroup: 5
    - lines_out:
      - L1213
      sources_out:
      - S3
      min_fault_a: 606.4955474676736
      sGroup: 5
    - lines_out:
      - L612
      sources_out:
      - S3
      min_fault_a: 604.6345586650618
      sGroup: 5
    - lines_out:
      - L15
      sources_out:
      - S3
      min_fault_a: 603.9141588325332
      sGroup: 5
    - lines_out:
      - L23
      sources_out:
      - S3
      min_fault_a: 603.7347302317802
      sGroup: 5
    - lines_out:
      - L914
      sources_out: []
      min_fault_a: 603.1088247538246
      sGroup: 5
    - lines_out:
      - L34
      sources_out:
      - S3
      min_fault_a: 600.1992708241717
      sGroup: 5
    - lines_out:
      - L49
      sources_out:
      - S1
      min_fault_a: 599.8693217501873
      sGroup: 5
    - lines_out:
      - L613
      sources_out:
      - S3
      min_fault_a: 599.5851193640943
      sGroup: 5
    - lines_out:
      - L34
      sources_out:
      - S2
      min_fault_a: 599.5773415694027
      sGroup: 5
    - lines_out:
      - L12
      sources_out:
      - S3
      min_fault_a: 598.500464413461
      sGroup: 5
    - lines_out:
      - L78
      sources_out:
      - S3
      min_fault_a: 596.1298655616737
      sGroup: 5
    - lines_out:
      - L45
      sources_out:
      - S3
      min_fault_a: 593.7065999570111
      sGroup: 5
    - lines_out:
      - L79
      sources_out:
      - S1
      min_fault_a: 590.0342657772612
      sGroup: 5
    - lines_out:
      - L79
      sources_out:
      - S8
      min_fault_a: 585.9480025714698
      sGroup: 5
    - lines_out:
      - L24
      sources_out:
      - S3
      min_fault_a: 585.3898745005904
      sGroup: 5
    - lines_out:
      - L1314
      sources_out:
      - S1
      min_fault_a: 583.0497787512744
      sGroup: 5
    - lines_out:
      - L49
      sources_out: []
      min_fault_a: 582.8075777737632
      sGroup: 5
    - lines_out:
      - L1314
      sources_out:
      - S2
      min_fault_a: 578.3364080103262
      sGroup: 5
    - lines_out:
      - L79
      sources_out:
      - S3
      min_fault_a: 578.0687849537009
      sGroup: 5
    - lines_out:
      - L78
      sources_out:
      - S1
      min_fault_a: 577.796940877987
      sGroup: 5
    - lines_out:
      - L914
      sources_out:
      - S2
      min_fault_a: 574.7188524347127
      sGroup: 5
    - lines_out:
      - L914
      sources_out:
      - S1
      min_fault_a: 573.2969007998906
      sGroup: 5
    - lines_out:
      - L49
      sources_out:
      - S2
      min_fault_a: 569.7763954425878
      sGroup: 5
    - lines_out:
      - L49
      sources_out:
      - S3
      min_fault_a: 557.3114271213968
      sGroup: 5
    - lines_out:
      - L1314
      sources_out:
      - S3
      min_fault_a: 526.9211556434072
      sGroup: 6
    - lines_out:
      - L914
      sources_out:
      - S3
      min_fault_a: 517.3183718381825
      sGroup: 6
  R914:
    relay: R914
    width_a: 105.0
    groups:
    - sGroup: 1
      lower_a: 950.8062729551859
      upper_a: 1055.806272955186
      StrVal: 475.40313647759297
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 2
      lower_a: 845.8062729551859
      upper_a: 950.8062729551859
      StrVal: 422.90313647759297
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 3
      lower_a: 740.8062729551859
      upper_a: 845.8062729551859
      StrVal: 370.40313647759297
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 4
      lower_a: 635.8062729551859
      upper_a: 740.8062729551859
      StrVal: 368.7695991532994
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 5
      lower_a: 530.8062729551859
      upper_a: 635.8062729551859
      StrVal: 368.7695991532994
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 6
      lower_a: 425.80627295518593
      upper_a: 530.8062729551859
      StrVal: 368.7695991532994
      TmMult: 0.025
      curve: standard inverse/IEC
    selection:
    - lines_out:
      - L1314
      sources_out:
      - S8
      min_fault_a: 1055.806272955186
      sGroup: 1
    - lines_out:
      - L1314
      sources_out: []
      min_fault_a: 970.9032938107179
      sGroup: 1
    - lines_out:
      - L1314
      sources_out:
      - S2
      min_fault_a: 927.98287920157
      sGroup: 2
    - lines_out:
      - L1314
      sources_out:
      - S1
      min_fault_a: 925.3309469687492
      sGroup: 2
    - lines_out:
      - L1314
      sources_out:
      - S6
      min_fault_a: 894.3524421520538
      sGroup: 2
    - lines_out:
      - L1314
      sources_out:
      - S3
      min_fault_a: 888.0560768843663
      sGroup: 2
    - lines_out:
      - L56
      sources_out:
      - S6
      min_fault_a: 776.8684307930075
      sGroup: 3
    - lines_out:
      - L613
      sources_out:
      - S8
      min_fault_a: 768.8262490940634
      sGroup: 3
    - lines_out:
      - L613
      sources_out:
      - S6
      min_fault_a: 765.8970563951594
      sGroup: 3
    - lines_out:
      - L78
      sources_out:
      - S6
      min_fault_a: 763.8513051517966
      sGroup: 3
    - lines_out:
      - L56
      sources_out:
      - S8
      min_fault_a: 762.7678816333939
      sGroup: 3
    - lines_out:
      - L25
      sources_out:
      - S6
      min_fault_a: 720.7424414160621
      sGroup: 4
    - lines_out:
      - L612
      sources_out:
      - S6
      min_fault_a: 719.8902624460104
      sGroup: 4
    - lines_out:
      - L613
      sources_out:
      - S1
      min_fault_a: 717.716542704641
      sGroup: 4
    - lines_out:
      - L1213
      sources_out:
      - S6
      min_fault_a: 715.0280247256143
      sGroup: 4
    - lines_out:
      - L47
      sources_out:
      - S6
      min_fault_a: 714.43618596806
      sGroup: 4
    - lines_out:
      - L613
      sources_out: []
      min_fault_a: 705.5122386903431
      sGroup: 4
    - lines_out:
      - L612
      sources_out:
      - S8
      min_fault_a: 705.4433469850163
      sGroup: 4
    - lines_out:
      - L25
      sources_out:
      - S8
      min_fault_a: 697.8095584800363
      sGroup: 4
    - lines_out:
      - L79
      sources_out:
      - S6
      min_fault_a: 696.3691199340248
      sGroup: 4
    - lines_out: []
      sources_out:
      - S6
      min_fault_a: 696.1132979561215
      sGroup: 4
    - lines_out:
      - L23
      sources_out:
      - S6
      min_fault_a: 694.55666301549
      sGroup: 4
    - lines_out:
      - L1213
      sources_out:
      - S8
      min_fault_a: 692.114501095563
      sGroup: 4
    - lines_out:
      - L611
      sources_out:
      - S6
      min_fault_a: 690.7979049018122
      sGroup: 4
    - lines_out:
      - L56
      sources_out: []
      min_fault_a: 688.907984982862
      sGroup: 4
    - lines_out:
      - L1011
      sources_out:
      - S6
      min_fault_a: 687.5148483954198
      sGroup: 4
    - lines_out:
      - L910
      sources_out:
      - S6
      min_fault_a: 687.0203509771057
      sGroup: 4
    - lines_out:
      - L613
      sources_out:
      - S2
      min_fault_a: 680.9152780243631
      sGroup: 4
    - lines_out:
      - L612
      sources_out:
      - S1
      min_fault_a: 670.5670872616287
      sGroup: 4
    - lines_out: []
      sources_out:
      - S8
      min_fault_a: 668.5461810527067
      sGroup: 4
    - lines_out:
      - L78
      sources_out: []
      min_fault_a: 668.546167344689
      sGroup: 4
    - lines_out:
      - L78
      sources_out:
      - S8
      min_fault_a: 668.5461673446861
      sGroup: 4
    - lines_out:
      - L23
      sources_out:
      - S8
      min_fault_a: 667.4145868864777
      sGroup: 4
    - lines_out:
      - L613
      sources_out:
      - S3
      min_fault_a: 664.3620361951728
      sGroup: 4
    - lines_out:
      - L611
      sources_out:
      - S8
      min_fault_a: 658.2385996866334
      sGroup: 4
    - lines_out:
      - L1011
      sources_out:
      - S8
      min_fault_a: 657.0908364389641
      sGroup: 4
    - lines_out:
      - L47
      sources_out: []
      min_fault_a: 654.2855018649418
      sGroup: 4
    - lines_out:
      - L1213
      sources_out:
      - S1
      min_fault_a: 654.2481517469076
      sGroup: 4
    - lines_out:
      - L910
      sources_out:
      - S8
      min_fault_a: 653.8242587374247
      sGroup: 4
    - lines_out:
      - L612
      sources_out: []
      min_fault_a: 653.3887427126858
      sGroup: 4
    - lines_out:
      - L45
      sources_out:
      - S6
      min_fault_a: 653.328939731379
      sGroup: 4
    - lines_out:
      - L56
      sources_out:
      - S2
      min_fault_a: 652.9100446773737
      sGroup: 4
    - lines_out:
      - L25
      sources_out: []
      min_fault_a: 641.7521458696413
      sGroup: 4
    - lines_out:
      - L56
      sources_out:
      - S1
      min_fault_a: 641.572659847321
      sGroup: 4
    - lines_out:
      - L78
      sources_out:
      - S2
      min_fault_a: 641.2180965989588
      sGroup: 4
    - lines_out:
      - L25
      sources_out:
      - S1
      min_fault_a: 641.185643337769
      sGroup: 4
    - lines_out:
      - L23
      sources_out:
      - S1
      min_fault_a: 639.7886850582975
      sGroup: 4
    - lines_out:
      - L34
      sources_out:
      - S6
      min_fault_a: 639.302133466263
      sGroup: 4
    - lines_out:
      - L12
      sources_out:
      - S1
      min_fault_a: 638.254218703069
      sGroup: 4
    - lines_out:
      - L15
      sources_out:
      - S1
      min_fault_a: 638.2472561734679
      sGroup: 4
    - lines_out:
      - L12
      sources_out:
      - S6
      min_fault_a: 638.1513911112651
      sGroup: 4
    - lines_out:
      - L1213
      sources_out: []
      min_fault_a: 637.9782177916911
      sGroup: 4
    - lines_out: []
      sources_out:
      - S1
      min_fault_a: 636.738369303213
      sGroup: 4
    - lines_out:
      - L47
      sources_out:
      - S1
      min_fault_a: 636.7279626813836
      sGroup: 4
    - lines_out:
      - L612
      sources_out:
      - S2
      min_fault_a: 635.1842006858899
      sGroup: 5
    - lines_out:
      - L47
      sources_out:
      - S2
      min_fault_a: 632.8209484197812
      sGroup: 5
    - lines_out:
      - L15
      sources_out:
      - S6
      min_fault_a: 632.7090498620844
      sGroup: 5
    - lines_out:
      - L45
      sources_out:
      - S1
      min_fault_a: 630.9064511552772
      sGroup: 5
    - lines_out:
      - L12
      sources_out:
      - S8
      min_fault_a: 630.7401524622993
      sGroup: 5
    - lines_out:
      - L12
      sources_out: []
      min_fault_a: 628.7887799427551
      sGroup: 5
    - lines_out:
      - L24
      sources_out:
      - S6
      min_fault_a: 628.1588069398659
      sGroup: 5
    - lines_out:
      - L23
      sources_out: []
      min_fault_a: 626.2180704804501
      sGroup: 5
    - lines_out:
      - L49
      sources_out:
      - S6
      min_fault_a: 625.9497409758097
      sGroup: 5
    - lines_out:
      - L45
      sources_out:
      - S8
      min_fault_a: 624.2860906188383
      sGroup: 5
    - lines_out: []
      sources_out: []
      min_fault_a: 620.9856519292156
      sGroup: 5
    - lines_out:
      - L1213
      sources_out:
      - S2
      min_fault_a: 619.3009151791763
      sGroup: 5
    - lines_out:
      - L612
      sources_out:
      - S3
      min_fault_a: 618.9356655294761
      sGroup: 5
    - lines_out:
      - L15
      sources_out: []
      min_fault_a: 618.3787530395123
      sGroup: 5
    - lines_out:
      - L23
      sources_out:
      - S2
      min_fault_a: 615.6072296897756
      sGroup: 5
    - lines_out:
      - L45
      sources_out: []
      min_fault_a: 615.1565009372612
      sGroup: 5
    - lines_out:
      - L47
      sources_out:
      - S3
      min_fault_a: 614.6655244100264
      sGroup: 5
    - lines_out:
      - L24
      sources_out:
      - S1
      min_fault_a: 613.0727135910995
      sGroup: 5
    - lines_out:
      - L79
      sources_out: []
      min_fault_a: 608.3038967616191
      sGroup: 5
    - lines_out:
      - L56
      sources_out:
      - S3
      min_fault_a: 606.5206129410101
      sGroup: 5
    - lines_out:
      - L34
      sources_out:
      - S1
      min_fault_a: 606.4223067513195
      sGroup: 5
    - lines_out:
      - L25
      sources_out:
      - S2
      min_fault_a: 604.3091951398573
      sGroup: 5
    - lines_out:
      - L1213
      sources_out:
      - S3
      min_fault_a: 603.3751297238293
      sGroup: 5
    - lines_out: []
      sources_out:
      - S2
      min_fault_a: 602.8843827606739
      sGroup: 5
    - lines_out:
      - L34
      sources_out:
      - S8
      min_fault_a: 601.8446303519908
      sGroup: 5
    - lines_out:
      - L49
      sources_out:
      - S8
      min_fault_a: 601.8321882952052
      sGroup: 5
    - lines_out:
      - L24
      sources_out:
      - S8
      min_fault_a: 601.4246338433883
      sGroup: 5
    - lines_out:
      - L15
      sources_out:
      - S8
      min_fault_a: 601.1206850336971
      sGroup: 5
    - lines_out:
      - L47
      sources_out:
      - S8
      min_fault_a: 599.4842349656866
      sGroup: 5
    - lines_out:
      - L611
      sources_out: []
      min_fault_a: 597.477157236875
      sGroup: 5
    - lines_out:
      - L15
      sources_out:
      - S2
      min_fault_a: 597.1137566114023
      sGroup: 5
    - lines_out:
      - L24
      sources_out: []
      min_fault_a: 596.4114823929943
      sGroup: 5
    - lines_out:
      - L45
      sources_out:
      - S2
      min_fault_a: 593.0844244879914
      sGroup: 5
    - lines_out:
      - L1011
      sources_out: []
      min_fault_a: 591.6730245439909
      sGroup: 5
    - lines_out:
      - L34
      sources_out: []
      min_fault_a: 591.4417413689753
      sGroup: 5
    - lines_out:
      - L12
      sources_out:
      - S2
      min_fault_a: 590.9391541233244
      sGroup: 5
    - lines_out:
      - L25
      sources_out:
      - S3
      min_fault_a: 588.598705661004
      sGroup: 5
    - lines_out:
      - L79
      sources_out:
      - S2
      min_fault_a: 587.9531967434051
      sGroup: 5
    - lines_out:
      - L24
      sources_out:
      - S2
      min_fault_a: 586.4628138269765
      sGroup: 5
    - lines_out: []
      sources_out:
      - S3
      min_fault_a: 586.4064271835555
      sGroup: 5
    - lines_out:
      - L910
      sources_out: []
      min_fault_a: 584.1420285377711
      sGroup: 5
    - lines_out:
      - L611
      sources_out:
      - S1
      min_fault_a: 582.3740123398279
      sGroup: 5
    - lines_out:
      - L15
      sources_out:
      - S3
      min_fault_a: 579.8893665213984
      sGroup: 5
    - lines_out:
      - L1011
      sources_out:
      - S1
      min_fault_a: 577.0179864091584
      sGroup: 5
    - lines_out:
      - L23
      sources_out:
      - S3
      min_fault_a: 576.9689844419815
      sGroup: 5
    - lines_out:
      - L34
      sources_out:
      - S2
      min_fault_a: 575.312516742184
      sGroup: 5
    - lines_out:
      - L34
      sources_out:
      - S3
      min_fault_a: 575.0638001459653
      sGroup: 5
    - lines_out:
      - L12
      sources_out:
      - S3
      min_fault_a: 572.9493407710435
      sGroup: 5
    - lines_out:
      - L49
      sources_out:
      - S1
      min_fault_a: 572.4149577638726
      sGroup: 5
    - lines_out:
      - L611
      sources_out:
      - S2
      min_fault_a: 568.3648434741308
      sGroup: 5
    - lines_out:
      - L45
      sources_out:
      - S3
      min_fault_a: 567.9769226593941
      sGroup: 5
    - lines_out:
      - L910
      sources_out:
      - S1
      min_fault_a: 566.7842053527222
      sGroup: 5
    - lines_out:
      - L78
      sources_out:
      - S3
      min_fault_a: 566.3944562390942
      sGroup: 5
    - lines_out:
      - L79
      sources_out:
      - S1
      min_fault_a: 564.1655970670088
      sGroup: 5
    - lines_out:
      - L1011
      sources_out:
      - S2
      min_fault_a: 564.150575738947
      sGroup: 5
    - lines_out:
      - L79
      sources_out:
      - S8
      min_fault_a: 562.8939832757997
      sGroup: 5
    - lines_out:
      - L24
      sources_out:
      - S3
      min_fault_a: 560.5166146480129
      sGroup: 5
    - lines_out:
      - L910
      sources_out:
      - S2
      min_fault_a: 558.9663519105684
      sGroup: 5
    - lines_out:
      - L49
      sources_out: []
      min_fault_a: 556.7544484584317
      sGroup: 5
    - lines_out:
      - L79
      sources_out:
      - S3
      min_fault_a: 553.2248964323246
      sGroup: 5
    - lines_out:
      - L78
      sources_out:
      - S1
      min_fault_a: 549.3133948176577
      sGroup: 5
    - lines_out:
      - L49
      sources_out:
      - S2
      min_fault_a: 543.3973298383553
      sGroup: 5
    - lines_out:
      - L49
      sources_out:
      - S3
      min_fault_a: 530.6795706982223
      sGroup: 6
    - lines_out:
      - L611
      sources_out:
      - S3
      min_fault_a: 524.148765011976
      sGroup: 6
    - lines_out:
      - L1011
      sources_out:
      - S3
      min_fault_a: 520.3916781945968
      sGroup: 6
    - lines_out:
      - L910
      sources_out:
      - S3
      min_fault_a: 509.5110950511685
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
      lower_a: 728.9160394095352
      upper_a: 808.9160394095352
      StrVal: 557.2475870473379
      TmMult: 0.025
      curve: standard inverse/IEC
    - sGroup: 2
      lower_a: 648.9160394095352
      upper_a: 728.9160394095352
      StrVal: 557.2475870473379
      TmMult: 0.025
      curve: standard inverse/IEC
    selection:
    - lines_out:
      - L47
      sources_out:
      - S8
      min_fault_a: 808.9160394095352
      sGroup: 1
    - lines_out:
      - L47
      sources_out:
      - S6
      min_fault_a: 779.305190663649
      sGroup: 1
    - lines_out:
      - L47
      sources_out: []
      min_fault_a: 713.4944526564258
      sGroup: 2
    - lines_out:
      - L47
      sources_out:
      - S1
      min_fault_a: 701.5346459553112
      sGroup: 2
    - lines_out:
      - L47
      sources_out:
      - S2
      min_fault_a: 687.2417678116959
      sGroup: 2
    - lines_out:
      - L47
      sources_out:
      - S3
      min_fault_a: 670.6217077197261
      sGroup: 2
