#import "../template.typ": *

= Limitations <sec-limitations>

#set par(justify: false)

*Claims that do not hold.* By the rule of @sec-plan (inconclusive: the corrected
interval contains the threshold; contradicted: it lies wholly below):
#for s in v("limits.failing") [
  - #s
]

*Findings against the method.*
#for s in v("limits.against") [
  - #s
]

*Of this reproduction.* The paper's own recording is not available, so its claims are
tested on other gestures: synthetic ones, whose exact derivatives the paper did not have,
and public recordings of other movements. The readings turn the paper's words ("close to",
"about", "abruptly") into numbers; they were fixed before the data, but another reading
would move some verdicts, as the sensitivity sweeps show for the processing choices. The
primary endpoints pool few units, so their intervals are wide and the correction across
the claims widens them further: a claim can fail to be reproduced because the evidence is
thin rather than because it is false. The instantaneous measures are themselves estimates:
the verdicts against the exact ground truth of the synthetic families show how much that
matters.
