problem:
  name: maze2
  domain: maze
  objects:
  - name: c0_0
    type: cell
  - name: c0_1
    type: cell
  - name: c0_2
    type: cell
  - name: c0_3
    type: cell
  - name: c0_4
    type: cell
  - name: c0_5
    type: cell
  - name: c1_0
    type: cell
  - name: c1_1
    type: cell
  - name: c1_2
    type: cell
  - name: c1_3
    type: cell
  - name: c1_4
    type: cell
  - name: c1_5
    type: cell
  - name: c2_0
    type: cell
  - name: c2_1
    type: cell
  - name: c2_2
    type: cell
  - name: c2_3
    type: cell
  - name: c2_4
    type: cell
  - name: c2_5
    type: cell
  - name: c3_0
    type: cell
  - name: c3_1
    type: cell
  - name: c3_2
    type: cell
  - name: c3_3
    type: cell
  - name: c3_4
    type: cell
  - name: c3_5
    type: cell
  - name: cake
    type: pushable
  init:
  - atom: at cake c0_4
  - atom: centred cake
  - atom: ee-at-left cake
  - atom: free c0_0
  - atom: free c0_1
  - atom: free c0_2
  - atom: free c0_3
  - atom: free c0_5
  - atom: free c1_0
  - atom: free c1_1
  - atom: free c1_2
  - atom: free c1_3
  - atom: free c1_4
  - atom: free c1_5
  - atom: free c2_0
  - atom: free c2_1
  - atom: free c2_2
  - atom: free c2_3
  - atom: free c2_4
  - atom: free c2_5
  - atom: free c3_0
  - atom: free c3_1
  - atom: free c3_2
  - atom: free c3_3
  - atom: free c3_4
  - atom: free c3_5
  - atom: step-far c0_0 c1_0
  - atom: step-left c0_0 c0_1
  - atom: step-far c0_1 c1_1
  - atom: step-right c0_1 c0_0
  - atom: step-far c0_2 c1_2
  - atom: step-left c0_2 c0_3
  - atom: step-left c0_3 c0_4
  - atom: step-right c0_3 c0_2
  - atom: step-left c0_4 c0_5
  - atom: step-right c0_4 c0_3
  - atom: step-right c0_5 c0_4
  - atom: step-far c1_0 c2_0
  - atom: step-close c1_0 c0_0
  - atom: step-left c1_0 c1_1
  - atom: step-far c1_1 c2_1
  - atom: step-close c1_1 c0_1
  - atom: step-right c1_1 c1_0
  - atom: step-far c1_2 c2_2
  - atom: step-close c1_2 c0_2
  - atom: step-left c1_2 c1_3
  - atom: step-far c1_3 c2_3
  - atom: step-left c1_3 c1_4
  - atom: step-right c1_3 c1_2
  - atom: step-far c1_4 c2_4
  - atom: step-left c1_4 c1_5
  - atom: step-right c1_4 c1_3
  - atom: step-far c1_5 c2_5
  - atom: step-right c1_5 c1_4
  - atom: step-far c2_0 c3_0
  - atom: step-close c2_0 c1_0
  - atom: step-left c2_0 c2_1
  - atom: step-far c2_1 c3_1
  - atom: step-close c2_1 c1_1
  - atom: step-left c2_1 c2_2
  - atom: step-right c2_1 c2_0
  - atom: step-far c2_2 c3_2
  - atom: step-close c2_2 c1_2
  - atom: step-left c2_2 c2_3
  - atom: step-right c2_2 c2_1
  - atom: step-far c2_3 c3_3
  - atom: step-close c2_3 c1_3
  - atom: step-left c2_3 c2_4
  - atom: step-right c2_3 c2_2
  - atom: step-far c2_4 c3_4
  - atom: step-close c2_4 c1_4
  - atom: step-left c2_4 c2_5
  - atom: step-right c2_4 c2_3
  - atom: step-far c2_5 c3_5
  - atom: step-close c2_5 c1_5
  - atom: step-right c2_5 c2_4
  - atom: step-close c3_0 c2_0
  - atom: step-left c3_0 c3_1
  - atom: step-close c3_1 c2_1
  - atom: step-left c3_1 c3_2
  - atom: step-right c3_1 c3_0
  - atom: step-close c3_2 c2_2
  - atom: step-left c3_2 c3_3
  - atom: step-right c3_2 c3_1
  - atom: step-close c3_3 c2_3
  - atom: step-left c3_3 c3_4
  - atom: step-right c3_3 c3_2
  - atom: step-close c3_4 c2_4
  - atom: step-left c3_4 c3_5
  - atom: step-right c3_4 c3_3
  - atom: step-close c3_5 c2_5
  - atom: step-right c3_5 c3_4
  goal:
    and:
    - atom: at cake c2_1
    - atom: centred cake
