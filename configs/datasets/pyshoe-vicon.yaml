name: pyshoe-vicon
title: University of Toronto foot-mounted inertial navigation dataset, the 56 VICON trials
origin: "IEEE DataPort, doi 10.21227/v1z6-9z84 (code: GitHub utiasSTARS/pyshoe); the MAT files as redistributed in GitHub mtahakoroglu/gait-driven-inertial-navigation-dataset, data/vicon/processed/"
url: https://github.com/mtahakoroglu/gait-driven-inertial-navigation-dataset/tree/b3b804e142976fe831a53b732bcb1429c5a1d622/data/vicon/processed  # the commit whose files the checksums below list
licence: unclear (the redistributor's MIT notice; the publishers give none)
citation: 'B. Wagstaff, V. Peretroukhin, J. Kelly, "Robust Data-Driven Zero-Velocity Detection for Foot-Mounted Inertial Navigation", IEEE Sensors Journal 20(2), 957-967, 2019; dataset: "University of Toronto Foot-Mounted Inertial Navigation Dataset", IEEE DataPort, 2021, doi 10.21227/v1z6-9z84'
folder: pyshoe-vicon
files: ["*.mat"]
format: pyshoe-vicon
imus: [1]
rate: 200 # Hz
truth:
  kind: trajectory
  source: VICON foot position per IMU sample (variable gt, m, z up)
floor: uneven  # walking, running, stairs and crawling in one motion-capture area
published:
  - metric: armse_2d_m
    value: 0.054
    method: PyShoe EKF, best of five detectors, threshold tuned on each trial (best_error, mean of 56)
    source: best_error stored in each trial file (dataset README)
  - metric: armse_2d_m
    value: 0.059
    method: PyShoe EKF with SHOE, threshold tuned on each trial (trial_error[0], mean of 56)
    source: trial_error stored in each trial file (dataset README)
checksums:  # bytes and SHA-256 by pdrbench datasets --checksums pyshoe-vicon
  - {file: 2017-11-22-11-22-03.mat, bytes: 780120, sha256: 675ad4939698c3a9802f0ac1f0e55bb1f2eafbd562ca9b83382859675dd8791f}
  - {file: 2017-11-22-11-22-46.mat, bytes: 811680, sha256: 74fbf90e51f4f07b1c0b230f0407efcbb93995ae14d6bfad0feea3b87b6eab88}
  - {file: 2017-11-22-11-23-25.mat, bytes: 855360, sha256: dc5dd658d5488201d5b06fe2d343f19da9f745894beab4a2e49defe04c15c55d}
  - {file: 2017-11-22-11-25-20.mat, bytes: 640080, sha256: 260275fd853993d56d67be672047c2bc2618f5d1be6ab06d89dda1dc9f9aaca0}
  - {file: 2017-11-22-11-26-05.mat, bytes: 904320, sha256: ead9f97bc18c159f771f77c0c814f8c471919a28b03aab713f02ff1e2f3aaa66}
  - {file: 2017-11-22-11-26-46.mat, bytes: 787920, sha256: ef5bb0ccef17f631664dfd5a84e9e9ba4d75ad898f89323341a6a0d26ad3bfdf}
  - {file: 2017-11-22-11-27-30.mat, bytes: 683400, sha256: 9daa38ec78f6ca7cfea325b8dea7be6e1bc3776fb27108e755bcbfa37a683f8c}
  - {file: 2017-11-22-11-28-03.mat, bytes: 625800, sha256: 69f019455912c5c7e40762fa9d52c51c04eefb7a9daf0855e5bdc28092828c73}
  - {file: 2017-11-22-11-28-39.mat, bytes: 652088, sha256: 42717f61705fc5a689c4d2ec29086365871ad671cc5ff3c22795100545123eef}
  - {file: 2017-11-22-11-30-14.mat, bytes: 1078800, sha256: e6b7da10caa70c133fcd33f98e476aa11b70f15040687adb52d4a27dbac6bba1}
  - {file: 2017-11-22-11-35-59.mat, bytes: 945360, sha256: 557ea45822159bccbf55f0a9cd7d17f658dcbda994e9687a1c7dd3283da92304}
  - {file: 2017-11-22-11-36-45.mat, bytes: 684848, sha256: 5d41b3bb3ba22cc6a0610f79af0ac01b783b17d98154483db1911df045b9da44}
  - {file: 2017-11-22-11-37-47.mat, bytes: 1128608, sha256: 27c2e69e2ac6100583f972ed35884bc5fc327f05e219700e326126cac7ab6cb4}
  - {file: 2017-11-22-11-38-45.mat, bytes: 1167480, sha256: dcdf3928a10b68b4a2e0dc21646c559f936041239359c6de24f68a887e2f1280}
  - {file: 2017-11-22-11-39-47.mat, bytes: 827528, sha256: c8b9628ee5f2d4064edc11ca2f8e85f7be6e1497a090254ec5223ab7dd1081de}
  - {file: 2017-11-22-11-40-44.mat, bytes: 1216688, sha256: fbd9445e9e3ae20347f6ed5ed8473b2ecffd1d2511eb6dff0df618af907b525e}
  - {file: 2017-11-22-11-44-47.mat, bytes: 661440, sha256: 6eeefa3aacf01b1d77d842aa12aa55e92d35fe4615320cbbc35d081bac0c4903}
  - {file: 2017-11-22-11-48-35.mat, bytes: 493560, sha256: 8c8696449951ba999cd2e77cd634ad2abdc1d7c980c47f2c27293aa889c31c08}
  - {file: 2017-11-22-11-49-03.mat, bytes: 517320, sha256: db66d54b0576adc69299157fb779375ca749fdf2ed4001e344c3598e63faa8db}
  - {file: 2017-11-22-11-49-29.mat, bytes: 1335848, sha256: ead34d00915296df93277df41c4a63de7139de2986be824fc17c48051653b2c8}
  - {file: 2017-11-22-11-50-42.mat, bytes: 893760, sha256: 1888dcab6ff1df8fe988b44323ae2f5424eacf520c40c561e053ddfd72947c13}
  - {file: 2017-11-22-11-51-23.mat, bytes: 750600, sha256: 511714069dace364886e229cc9d806185b1f1067822ea0a6f4564d6af044d0e7}
  - {file: 2017-11-22-11-52-02.mat, bytes: 412208, sha256: 4d7682effb3c871492b09950e4903d5485b66ff8ee6959316b1db472f47192de}
  - {file: 2017-11-27-11-11-24.mat, bytes: 505680, sha256: 3319204516ead390de85015216124e7deaded535e539a60940f78543c8e00efe}
  - {file: 2017-11-27-11-11-53.mat, bytes: 495008, sha256: b4d88db039fabae92ce11394935a1525c6a3228835d1dbca6516e7505d84cd3a}
  - {file: 2017-11-27-11-12-18.mat, bytes: 531600, sha256: d326d317076fa38dd48eebcfcdfb558b35cc18ca4e9f9e68065fe30908056558}
  - {file: 2017-11-27-11-12-44.mat, bytes: 532320, sha256: d9c18e7659c2f81c652c2a2e32073b54c09e97a8f4cf5d981413a1c8db8a9bc9}
  - {file: 2017-11-27-11-13-10.mat, bytes: 651600, sha256: 2d9eb825f44924ba481723c4bc521ab25e5225326f9d51499b3f02f1689b63fe}
  - {file: 2017-11-27-11-13-41.mat, bytes: 453368, sha256: eb2c430bee1254a82e84167c5f2f237dc25fafcb3f0b85c698c8e35a8f7cf02b}
  - {file: 2017-11-27-11-14-03.mat, bytes: 461888, sha256: c2d7238431640233afc1f60f85d59649dd9d4e4abc6c1fb0be85e293bfc63990}
  - {file: 2017-11-27-11-14-52.mat, bytes: 398528, sha256: 1f3908a8e715a6e8270082e8f47153a38815eb5026700905e543b681b077d4cb}
  - {file: 2017-11-27-11-17-28.mat, bytes: 615360, sha256: e5a7cb7bd5b2f8b91daebc31684d4ebdefb03f35eaec191a29b399e1fd837ce3}
  - {file: 2017-11-27-11-18-11.mat, bytes: 1066680, sha256: e6ae15ccdb5187d2e8178179eead76da276905eb66f24c23a6b8eaaba70551af}
  - {file: 2017-11-27-11-19-16.mat, bytes: 610808, sha256: 77ea46e19a1f7074cdee86a419371fbd411bcd033ccdaccbbc028c9200e88935}
  - {file: 2017-11-27-11-22-22.mat, bytes: 625688, sha256: f6ab2f607f69b702fa5445d8abfeaaeef44084a7440b1c47aff42dfac128e1ec}
  - {file: 2017-11-27-11-23-18.mat, bytes: 624240, sha256: bf08d74a06f851a0212a1adb0d7ac7bd10a848db647b1c2b228ee0206933104f}
  - {file: 2017-11-27-11-24-07.mat, bytes: 1020120, sha256: 911d988600f21d4050665841dcd30329dd6f43b1bc6ded02cf7178d3c5549ac0}
  - {file: 2017-11-27-11-25-12.mat, bytes: 900720, sha256: 966bf9372908041ebe52520642a60969b585b1b2dec7f47cf270450de3a412b0}
  - {file: 2017-12-15-17-59-19.mat, bytes: 605040, sha256: 8ca638fe35cc7877603ae08bf9c68831dddf5c5a0c20abc7da4731ee03d91012}
  - {file: 2017-12-15-17-59-50.mat, bytes: 409560, sha256: 04a4a0b3ade12508c47fe221bff1b905fb38391733f0d7468d1e593d33b61534}
  - {file: 2017-12-15-18-00-13.mat, bytes: 505320, sha256: 04149f91ce9121ad09bf6db60cb595bc4ada75af488246a0cb334302020cd48b}
  - {file: 2017-12-15-18-00-40.mat, bytes: 474480, sha256: d8a8cc3c4a5ef40ca181d77614f532cf809cb994034affabb6d56a050c7a59c1}
  - {file: 2017-12-15-18-01-18.mat, bytes: 572280, sha256: 6a33bc9780b5e71d8d676243f0a34348e467119a6658e314952590d0e2dd03fd}
  - {file: 2017-12-15-18-01-51.mat, bytes: 645480, sha256: 493954306966f11388fa2b47f013890eb644c1dbe7562fcecea728f5af7acf24}
  - {file: 2017-12-15-18-02-28.mat, bytes: 598200, sha256: 143a04a0d040d674dbcacbc7777276c376c5b79125d6abc83afdb0d84e700da4}
  - {file: 2017-12-15-18-03-05.mat, bytes: 602880, sha256: e0285d8f6a7c97bf9a1ced89bff763a1d9d8defea1f0fc5658f8ba2c4ab98b11}
  - {file: 2018-02-09-11-16-53.mat, bytes: 1472280, sha256: 122f918593dd083483077edc3b16d4ab89dc8b52edc10b3e2c1a6a2e68866add}
  - {file: 2018-02-09-11-18-04.mat, bytes: 2084160, sha256: 3f9f422bcb667500789f67abcf20c0b75977807679bf9cee888ae26347ed7229}
  - {file: 2018-02-09-11-19-39.mat, bytes: 1849320, sha256: 65c5e5100d718ea239637affbba3e26ad9e3e2051555e9a37bbc6e2e49291d87}
  - {file: 2018-02-09-11-22-01.mat, bytes: 2308680, sha256: b5216015adb216995e617a229d57d0cd3286d18505137265e71a4ded1ec930e6}
  - {file: 2018-02-09-11-29-43.mat, bytes: 1415408, sha256: fdb57e7dc75d800e0f8808e986f2165d2f455768333d5487f419812a755fc8c5}
  - {file: 2018-02-09-11-32-01.mat, bytes: 844560, sha256: c8999b6c9ea808150ae185369fed68bf670b03a3322b04b9c97a6f50f4bc0e44}
  - {file: 2018-02-22-10-08-52.mat, bytes: 725288, sha256: dab56e2f59ae79862fc0eff7d0d73fe6d6207f89b22e7e3dce3602501b6527f0}
  - {file: 2018-02-22-10-09-36.mat, bytes: 591600, sha256: 742db36357711c29934ce5137371edf5f24451079dca646650d7f8df2221d908}
  - {file: 2018-02-22-10-10-29.mat, bytes: 468120, sha256: 4c557b9883bfcafb1eafbca2a552eee0886c0ede2ed44d7a7b4d56c0c8ff7c44}
  - {file: 2018-02-22-10-10-56.mat, bytes: 390968, sha256: 4a1e1c57a95865437f4ce0d1c395e46e0e429039b741f9436e4834aef31f1cda}
