%YAML:1.01, 2, 3, 4unts:
      - 4
  7   - 4
   scaling:
      method: stan633299351e-01
      scale:
         - 1.9900743559037011e+00
         - 1.9900743559037011e+00
   kernel: rbf
   C: 1.
   gamma: 2.5000000000000000e-01
   class_weights:
      mode: auto
      weights:
         - 0.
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
         -
            C: 1.
            gamma: 1.
            gamma_d_: 1.
         -
            C: 10.
            gamma: 2.5000000000000000e-01
            gamma_factor: 5.0, 5 ]
ccvfh:
   format: ccvfh-model/2
   descriptor: t
   dimension: 2
   parameters: "json:{}"
   cla class_counts:
      - 4
  7   - 4
   scaling:
      method: stan633299351e-01
      scale:
         - 1.9900743559037011e+00
         - 1.9900743559037011e+00
   kernel: rbf
   C: 1.
   gamma: 2.5000000000000000e-01
   class_weights:
      mode: auto
      weights:
         - 0.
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
         -
            C: 1.
            gamma: 1.
            gamma_d_: 1.
         -
            C: 10.
            gamma: 2.5000000000000000e-01
            gamma_factor: 5.0000000000000000e-01
   oldmean_score: 1.
   content_checksum: "fnv1a64:fcf0bd180607da1a"
