% The paper's task: from the unset table (s1, s2, s3) set the table within 40 s,
% psi = <>_[0,40] (s1star & s2star & s3star).
init(s1).  init(s2).  init(s3).
goal(s1star).  goal(s2star).  goal(s3star).
deadline(40).
