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
      data: [ 0, 1 ]
   class_weights: !!opencv-matrix
      rows: 2
      cols: 1
      dt: d
      data: [ 1., 1. ]
   sv_total: 6
   support_vectors:
      - [ -8.95533442e-01, -1.09454095e+00 ]
      - [ -1.09454095e+00, -8.95533442e-01 ]
      - [ -8.95533442e-01, -8.95533442e-01 ]
      - [ 8.95533442e-01, 8.95533442e-01 ]
      - [ 1.09454095e+00, 8.95533442e-01 ]
      - [ 8.95533442e-01, 1.09454095e+00 ]
   decision_functions:
      -
         sv_count: 6
         rho: -8.3131201575326052e-17
         alpha: [ 1.0418568640678078e-01, 1.0292501229154349e-01, 1.,
             -1., -1.0812161886454451e-01, -9.8989079833779900e-02 ]
         index: [ 0, 1, 2, 3, 4, 5 ]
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
               data: [ -1.09454095e+00, -1.09454095e+00, -8.95533442e-01,
                   -1.09454095e+00, -1.09454095e+00, -8.95533442e-01,
                   -8.95533442e-01, -8.95533442e-01 ]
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
               data: [ 8.95533442e-01, 8.95533442e-01, 1.09454095e+00,
                   8.95533442e-01, 8.95533442e-01, 1.09454095e+00,
                   1.09454095e+00, 1.09454095e+00 ]
            calibration:
               - 1.9900751113891602e-01
               - 1.9900751113891602e-01
               - 1.9900751113891602e-01
               - 1.9900751113891602e-01
   content_checksum: "fnv1a64:591f2b8bdb09ca84"
