name: gdin
title: Gait-driven inertial navigation dataset, 13 walks with measured footstep positions
origin: "GitHub repository mtahakoroglu/gait-driven-inertial-navigation-dataset, data/own/"
url: https://github.com/mtahakoroglu/gait-driven-inertial-navigation-dataset/tree/b3b804e142976fe831a53b732bcb1429c5a1d622/data/own  # the commit whose files the checksums below list
licence: MIT
citation: 'G. Cetin, M. T. Koroglu, "A New Dataset for Gait Driven Inertial Navigation", 2025 (arXiv preprint)'
folder: gdin
files: ["SensorConnectData_[0-9][0-9].csv"]
format: gdin
imus: [1]
rate: 200 # Hz (walks 31-40; walks 42-45 are 250 Hz filter output)
truth:
  kind: footsteps
  source: "<walk>.gcp.csv, the floor position of every footfall of the instrumented foot, measured on a tiled floor"
  align_stride: 3
floor: flat
published:
  - metric: footstep_error_mean_m
    per_file: {SensorConnectData_31.csv: 0.3122, SensorConnectData_32.csv: 0.5368, SensorConnectData_33.csv: 1.1683,
               SensorConnectData_36.csv: 1.2390, SensorConnectData_39.csv: 1.1105, SensorConnectData_45.csv: 1.7969}  # m
    method: PyShoe EKF with its LSTM detector; scored only where it found every stride (6 of 13 walks)
    source: the owners' output.log ("Average RMSE", a mean footstep error)
checksums:  # bytes and SHA-256 by pdrbench datasets --checksums gdin --with 'SensorConnectData_[0-9][0-9].mat'
  - {file: SensorConnectData_31.csv, bytes: 1366144, sha256: 42f58542638e44d621a0cddf0513f45d527449edef47c241996cb27be2d28ad2}
  - {file: SensorConnectData_31.mat, bytes: 946, sha256: a6bde7722c32633cde5db5499d6917a63d88a181ecae95545fcd16d36d9bf24d}
  - {file: SensorConnectData_32.csv, bytes: 2886343, sha256: ee4bfd9109e628ecad94de60429739fe538ea417a67792df0d31153f1813f540}
  - {file: SensorConnectData_32.mat, bytes: 1253, sha256: ae13e2ab8cdf5ea756e9de642a68c05a1ded404f105ed6653b02e13e0f2a1204}
  - {file: SensorConnectData_33.csv, bytes: 2171228, sha256: 1c1fcea7796575457f9a0aad66e4453db363e96c31222686200f16df830ccce5}
  - {file: SensorConnectData_33.mat, bytes: 1137, sha256: d3da566cfaab7ee89951dec2c8ba62ef16cf57f7873bfe59d8bbc8bffb9c209b}
  - {file: SensorConnectData_34.csv, bytes: 1014727, sha256: a2289b73434754e5af0fcc669f6387c8bb31abb733c61ec499bbabaebc528b7b}
  - {file: SensorConnectData_34.mat, bytes: 850, sha256: e967493c5daacef5110721ee191a8c5d8797a61ee5b2c860cdacff01468b47a4}
  - {file: SensorConnectData_35.csv, bytes: 1166759, sha256: 243fdb20e549ecb287dfd960652bf59a9c8c5ff3a3383b10ce963c2c567c925b}
  - {file: SensorConnectData_35.mat, bytes: 881, sha256: 612ffd00010fd8ca1e840d9043120b865e455be9dcccfba2cb5a768579f11e00}
  - {file: SensorConnectData_36.csv, bytes: 2235073, sha256: 50386c849461c5af510a454721198a87c29acaa1c18d5d3562efd43edcf13504}
  - {file: SensorConnectData_36.mat, bytes: 1246, sha256: 0da086805e766f4f440535747284b9504e07181a7d8c7f669b03bc1478f72051}
  - {file: SensorConnectData_38.csv, bytes: 1935529, sha256: c1ca8956f3f3f0eb89638ef5132c101b0c3226427daf291c58a6078786930e89}
  - {file: SensorConnectData_38.mat, bytes: 1298, sha256: efd3564d3e75a215711f521138e1eccbd1d6041d67cae71282d290c9f5d3ef07}
  - {file: SensorConnectData_39.csv, bytes: 3801680, sha256: d510a05cb4735830685748118bca3519f7a45598c665f06deb4145eb7325eff8}
  - {file: SensorConnectData_39.mat, bytes: 1427, sha256: 6e954ce59b75be301162118b9f7ff513c414e3c90802cc31b1262229238458a2}
  - {file: SensorConnectData_40.csv, bytes: 3415721, sha256: e0c3382c202be6a6086b4510abc4ebe5b17e01917fc94e5e384dce24f79accbc}
  - {file: SensorConnectData_40.mat, bytes: 1576, sha256: e0700131e1b102af4d96a0febed97d715eb4587a82f1af4c17720f6c3c9b66c6}
  - {file: SensorConnectData_42.csv, bytes: 4108293, sha256: 4a2c93fbe3aa8c048659346af63af27e9697999d81d71fc7c76710e7c4dfed11}
  - {file: SensorConnectData_42.mat, bytes: 1703, sha256: bf96ad28c72c74bc66ff78ac52c4bce41e3cdbbd32c4622bd8ad8c745c585238}
  - {file: SensorConnectData_43.csv, bytes: 2215500, sha256: 4ba0094539f70b4f57b8c6b366baa13be984bb1934e23c0df9412f30236f7e1e}
  - {file: SensorConnectData_43.mat, bytes: 1301, sha256: 7a8fae5ba5a255a5d62f1102482e128da381013381d09dcdcd43c57bc7c2d10c}
  - {file: SensorConnectData_44.csv, bytes: 2655907, sha256: d3d0db779c54c2865a26e0e6b82ed99541067a60e8e8046771dae7bdbf9e4098}
  - {file: SensorConnectData_44.mat, bytes: 1320, sha256: fd050550fc056cd110d905a899bd976abbc3b00e3dc158cf6078b17baacf78f5}
  - {file: SensorConnectData_45.csv, bytes: 3250593, sha256: 76800b5af984531d308a337e3bbe62e9cfbd7af26919b242a21cb6073c944a73}
  - {file: SensorConnectData_45.mat, bytes: 1424, sha256: 1c3af2fd55ec89779f05280e2c3199c4a8b91ec841cba3ea4c54d158e8d43f51}
