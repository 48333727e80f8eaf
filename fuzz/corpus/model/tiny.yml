%YAML:1.0
---
opencv_ml_svm:
   format: 3
   svmType: C_SVC
   kernel:
      type: RBF
      gamma: 2.5000000000000000e-01
   C: 1.
   term_criteria: { epsilon:1.0000000000000000e-03, iterations:1000000 }
   var_count: 2
   class_count: 2
   class_labels: !!opencv-matrix
      rows: 2
      cols: 1
      dt: i
      data: !!binary |
         MWkgICAgICAgICAgICAgICAgICAgICAgAAAAAAEAAAA=
   class_weights: !!opencv-matrix
      rows: 2
      cols: 1
      dt: d
      data: !!binary |
         MWQgICAgICAgICAgICAgICAgICAgICAgAAAAAAAA8D8AAAAAAADwPw==
   sv_total: 6
   support_vectors:
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgrkFlv+sZjL8=
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg6xmMv65BZb8=
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgrkFlv65BZb8=
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgrkFlP65BZT8=
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAg6xmMP65BZT8=
      - !!binary |
         ZiAgICAgICAgICAgICAgICAgICAgICAgrkFlP+sZjD8=
   decision_functions:
      -
         sv_count: 6
         rho: -8.3131201575326052e-17
         alpha: !!binary |
            ZCAgICAgICAgICAgICAgICAgICAgICAgVBTUw+mruj8wirspS1m6PwAAAAAAAPA/
            AAAAAAAA8L8XiAPB2627v3cWjCxZV7m/
         index: !!binary |
            aSAgICAgICAgICAgICAgICAgICAgICAgAAAAAAEAAAACAAAAAwAAAAQAAAAFAAAA
ccvfh:
   format: ccvfh-model/3
   descriptor: t
   dimension: 2
   parameters: "json:{}"
   classes:
      - a
      - b
   class_counts:
      - 4
      - 4
   scaling:
      method: standardise
      mean:
         - 5.5000000633299351e-01
         - 5.5000000633299351e-01
      scale:
         - 1.9900743559037011e+00
         - 1.9900743559037011e+00
   kernel: rbf
   C: 1.
   gamma: 2.5000000000000000e-01
   class_weights:
      mode: auto
      weights:
         - 1.
         - 1.
   cross_validation:
      folds: 2
      seed: "0"
      score: balanced_accuracy
      chosen: 0
      grid:
         -
            C: 1.
            gamma: 2.5000000000000000e-01
            gamma_factor: 5.0000000000000000e-01
            fold_scores:
               - 1.
               - 1.
            mean_score: 1.
         -
            C: 1.
            gamma: 5.0000000000000000e-01
            gamma_factor: 1.
            fold_scores:
               - 1.
               - 1.
            mean_score: 1.
   novelty:
      neighbours: 1
      scaling:
         method: standardise
         mean:
            - 5.5000000633299351e-01
            - 5.5000000633299351e-01
         scale:
            - 1.9900743559037011e+00
            - 1.9900743559037011e+00
      reject_below: 1.0000000000000000e-02
      classes:
         -
            reference: !!opencv-matrix
               rows: 4
               cols: 2
               dt: f
               data: !!binary |
                  MWYgICAgICAgICAgICAgICAgICAgICAg6xmMv+sZjL+uQWW/6xmMv+sZjL+uQWW/
                  rkFlv65BZb8=
            calibration:
               - 1.9900751113891602e-01
               - 1.9900751113891602e-01
               - 1.9900751113891602e-01
               - 1.9900751113891602e-01
         -
            reference: !!opencv-matrix
               rows: 4
               cols: 2
               dt: f
               data: !!binary |
                  MWYgICAgICAgICAgICAgICAgICAgICAgrkFlP65BZT/rGYw/rkFlP65BZT/rGYw/
                  6xmMP+sZjD8=
            calibration:
               - 1.9900751113891602e-01
               - 1.9900751113891602e-01
               - 1.9900751113891602e-01
               - 1.9900751113891602e-01
   content_checksum: "fnv1a64:3c4b2af87680e424"
